#!/usr/bin/python3
"""The lecture's curves, plotted from lightpack's CPU reference (the functions its shaders are
tested against): attenuation f(d) for a few (A0, A1, A2), with a range and with glTF's falloff,
and the spot factor across the fade band (docs/python.md#plotting-the-lectures-curves).

    PYTHONPATH=build/release/python examples/python/attenuation_curves.py docs/images/python-curves.png
"""
import sys

import numpy as np

import lightpack

DISTANCES = np.linspace(0, 10, 201)
ANGLES = np.linspace(0, 60, 241)  # degrees from the spot's axis

# (label, light): each a point light at the origin, the lecture's attenuation terms
ATTENUATIONS = [
    ("A = (1, 0, 0): no falloff", lightpack.Light.point((0, 0, 0))),
    ("A = (1, 0.35, 0.44)", lightpack.Light.point((0, 0, 0), attenuation=(1, 0.35, 0.44))),
    ("A = (0.2, 0, 0.1): clamped at 1 near", lightpack.Light.point((0, 0, 0), attenuation=(0.2, 0, 0.1))),
    ("A = (1, 0.35, 0.44), range 6", lightpack.Light.point((0, 0, 0), attenuation=(1, 0.35, 0.44), range=6)),
]
SPOTS = [(20, 30), (10, 30), (30, 30)]  # (inner, outer) half-angles; inner = outer: a hard edge


def curves():
    """The plotted values: {label: f(DISTANCES)} for attenuation, glTF's falloff with range 6, and
    {label: spot factor at ANGLES} for each (inner, outer)."""
    attenuation = {label: lightpack.distance_factor(light, DISTANCES) for label, light in ATTENUATIONS}
    gltf = lightpack.distance_factor(lightpack.Light.point((0, 0, 0), range=6), np.maximum(DISTANCES, 0.5), falloff="gltf")
    # A spot one unit above the floor, pointing down: the floor point at angle a is at (tan a, -1, 0).
    floor = np.stack([np.tan(np.radians(ANGLES)), -np.ones_like(ANGLES), np.zeros_like(ANGLES)], axis=-1)
    spot = {}
    for inner, outer in SPOTS:
        light = lightpack.Light.spot((0, 0, 0), (0, -1, 0), outer_angle=outer, inner_angle=inner)
        spot[f"inner {inner}°, outer {outer}°"] = lightpack.spot_factor(light, floor)
    return attenuation, gltf, spot


def plot(path):
    import matplotlib
    matplotlib.use("Agg")  # no display needed
    import matplotlib.pyplot as plt

    attenuation, gltf, spot = curves()
    figure, (left, right) = plt.subplots(1, 2, figsize=(10, 3.8), dpi=96)
    for label, f in attenuation.items():
        left.plot(DISTANCES, f, label=label)
    left.plot(np.maximum(DISTANCES, 0.5), np.minimum(gltf, 1.2), "k--", label="glTF 1/d², range 6 (above 1 near)")
    left.set(title="Attenuation f(d) = min(1, 1 / (d (d A2 + A1) + A0))", xlabel="distance d", ylabel="f", ylim=(0, 1.2))
    left.legend(fontsize=8)
    for label, s in spot.items():
        right.plot(ANGLES, s, label=label)
    right.set(title="Spot factor: linear in cosine across the band", xlabel="angle from the axis (degrees)",
              ylabel="spotF", ylim=(0, 1.05))
    right.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(path)


if __name__ == "__main__":
    plot(sys.argv[1] if len(sys.argv) > 1 else "curves.png")
