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

# Lights and cameras are values: they pickle (to Dask workers, multiprocessing) by their attributes.
# Materials and scenes belong to a scene's files and GPU data and do not: send paths instead.
_LIGHT_ATTRIBUTES = ("type", "position", "direction", "color", "intensity", "attenuation", "range", "outer_angle",
                     "inner_angle", "shadow", "name")
_CAMERA_ATTRIBUTES = ("type", "position", "target", "up", "fov_y", "height", "near", "far", "name")


def _light_from(attributes):
    light = Light.point((0, 0, 0))
    for name, value in attributes.items():
        setattr(light, name, value)
    return light


def _camera_from(attributes):
    return Camera(**attributes)


Light.__reduce__ = lambda self: (_light_from, ({name: getattr(self, name) for name in _LIGHT_ATTRIBUTES},))
Camera.__reduce__ = lambda self: (_camera_from, ({name: getattr(self, name) for name in _CAMERA_ATTRIBUTES},))

__all__ = [
    "Camera", "ContextError", "Error", "InputError", "Light", "LightList", "Material", "MaterialMap",
    "Renderer", "Scene", "__version__", "convert", "distance_factor", "light_factor", "pack",
    "read_image", "shade", "spot_factor", "validate",
]
