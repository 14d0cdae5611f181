"""lightpack from Python: the lecture's light model, scenes and headless renders as numpy arrays.

    import lightpack
    scene = lightpack.Scene.load("examples/four-lights.json")
    scene.lights[0].intensity = 2
    image = lightpack.Renderer(320, 240).render(scene)   # 240 x 320 x 3 float32, linear

docs/python.md is the reference.
"""
from ._lightpack import (  # noqa: F401  (the package's API)
    Camera,
    ContextError,
    Error,
    InputError,
    Light,
    LightList,
    Material,
    MaterialMap,
    Renderer,
    Scene,
    __version__,
    convert,
    distance_factor,
    light_factor,
    pack,
    read_image,
    shade,
    spot_factor,
    validate,
)

__all__ = [
    "Camera", "ContextError", "Error", "InputError", "Light", "LightList", "Material", "MaterialMap",
    "Renderer", "Scene", "__version__", "convert", "distance_factor", "light_factor", "pack",
    "read_image", "shade", "spot_factor", "validate",
]
