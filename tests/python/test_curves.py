"""examples/python/attenuation_curves.py plots the lecture's curves: its values are the ones
worked by hand here, and it writes its picture."""
import importlib.util
import math

import numpy as np
import pytest

from conftest import SOURCE


@pytest.fixture(scope="module")
def example():
    spec = importlib.util.spec_from_file_location("attenuation_curves", SOURCE / "examples/python/attenuation_curves.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_curves_are_the_lectures(example):
    attenuation, gltf, spot = example.curves()
    d = example.DISTANCES
    clamped = attenuation["A = (0.2, 0, 0.1): clamped at 1 near"]
    assert (clamped[d <= math.sqrt(8) - 0.01] == 1).all()  # 1 / (0.2 + 0.1 d²) ≥ 1 until d = √8
    assert clamped[-1] == pytest.approx(1 / 10.2)
    ranged = attenuation["A = (1, 0.35, 0.44), range 6"]
    assert ranged[d >= 6].max() == 0 and ranged[0] == 1
    assert gltf[np.searchsorted(d, 2)] == pytest.approx((1 - (2 / 6) ** 4) / 4, rel=1e-5)
    angles = example.ANGLES
    band = spot["inner 20°, outer 30°"]
    at25 = np.searchsorted(angles, 25)
    expected = (math.cos(math.radians(25)) - math.cos(math.radians(30))) / (math.cos(math.radians(20)) - math.cos(math.radians(30)))
    assert band[at25] == pytest.approx(expected, rel=1e-4)
    hard = spot["inner 30°, outer 30°"]
    assert hard[angles < 29.9].min() == 1 and hard[angles > 30.1].max() == 0


def test_it_writes_its_picture(example, tmp_path):
    example.plot(tmp_path / "curves.png")
    assert (tmp_path / "curves.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
