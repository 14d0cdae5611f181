"""The light model from Python: constructors, validate, pack, and the CPU reference over numpy
arrays, checked against values worked by hand from docs/lighting-model.md's formulas."""
import math

import numpy as np
import pytest

import lightpack as lp


def test_constructors_keep_what_they_are_given():
    spot = lp.Light.spot((0, 4, 0), (0, -1, 0), outer_angle=30, inner_angle=20, color=(1, 0.5, 0.25), intensity=2,
                         attenuation=(1, 0.1, 0.01), range=12, shadow=True, name="key")
    assert spot.type == "spot"
    assert spot.position == (0, 4, 0) and spot.direction == (0, -1, 0)
    assert spot.outer_angle == 30 and spot.inner_angle == 20 and spot.range == 12
    assert spot.attenuation == pytest.approx((1, 0.1, 0.01))
    assert spot.shadow and spot.name == "key"
    assert "spot light" in repr(spot) and "'key'" in repr(spot)
    sun = lp.Light.directional(np.array([0.0, -1.0, -1.0]))  # numpy vectors work as sequences
    assert sun.type == "directional" and sun.direction == (0, -1, -1)
    assert lp.Light.point((1, 2, 3)) == lp.Light.point([1, 2, 3])
    assert lp.Light.point((1, 2, 3)) != lp.Light.point((1, 2, 4))


def test_validate_words_each_problem():
    bad = lp.Light.spot((0, 1, 0), (0, -1, 0), outer_angle=30, inner_angle=35)
    problems = lp.validate(bad)
    assert len(problems) == 1 and problems[0].startswith("innerAngle 35")
    assert lp.validate(lp.Light.point((0, 0, 0))) == []
    negative = lp.Light.point((0, 0, 0), attenuation=(-1, 0, 0))
    assert any(p.startswith("attenuation") for p in lp.validate(negative))
    with pytest.raises(lp.InputError, match="falloff \"inverse\" is not one of"):
        lp.validate(bad, falloff="inverse")


def test_pack_is_the_shaders_vec4s():
    spot = lp.Light.spot((0, 4, 0), (0, -2, 0), outer_angle=60, inner_angle=0, color=(1, 0.5, 0), intensity=2,
                         attenuation=(1, 0.1, 0.01))
    sun = lp.Light.directional((0, -1, 0), intensity=3)
    packed = lp.pack([spot, sun])
    assert packed.shape == (2, 4, 4) and packed.dtype == np.float32
    # position w = 1; colour × intensity, w = cos(inner) = cos 0 = 1; unit axis, w = cos 60° = 0.5
    np.testing.assert_allclose(packed[0], [[0, 4, 0, 1], [2, 1, 0, 1], [0, -1, 0, 0.5], [1, 0.1, 0.01, 0]], atol=1e-6)
    # directional: the direction *to* the light, w = 0; not a spot (cosines -1 and -2); f = 1
    np.testing.assert_allclose(packed[1], [[0, 1, 0, 0], [3, 3, 3, -1], [0, 0, -1, -2], [1, 0, 0, 0]], atol=1e-6)
    with pytest.raises(lp.InputError, match="light 1: innerAngle"):
        lp.pack([sun, lp.Light.spot((0, 1, 0), (0, -1, 0), outer_angle=30, inner_angle=35)])


def test_distance_factor_is_the_lectures_clamped_attenuation():
    light = lp.Light.point((0, 0, 0), attenuation=(0.5, 0.1, 0.01))
    d = np.array([0.0, 1.0, 5.0, 10.0, 20.0])
    # by hand: 1/(0.5) = 2 -> clamped to 1; 1/(0.5+0.1+0.01) = 1.639 -> 1; 1/(0.5+0.5+0.25) = 0.8;
    # 1/(0.5+1+1) = 0.4; 1/(0.5+2+4) = 0.153846
    np.testing.assert_allclose(lp.distance_factor(light, d), [1, 1, 0.8, 0.4, 1 / 6.5], rtol=1e-6)
    grid = np.linspace(0, 30, 301).reshape(7, 43)  # any shape, kept
    expected = np.minimum(1, 1 / (grid * (grid * 0.01 + 0.1) + 0.5))
    np.testing.assert_allclose(lp.distance_factor(light, grid), expected, rtol=1e-6)


def test_range_rebases_to_zero_and_gltf_falls_off_as_inverse_square():
    ranged = lp.Light.point((0, 0, 0), attenuation=(1, 0, 1), range=3)
    fr = 1 / 10  # f(3) = 1 / (1 + 9)
    f2 = 1 / 5
    np.testing.assert_allclose(lp.distance_factor(ranged, [2.0, 3.0, 4.0]), [(f2 - fr) / (1 - fr), 0, 0], atol=1e-7)
    gltf = lp.Light.point((0, 0, 0))
    np.testing.assert_allclose(lp.distance_factor(gltf, [0.5, 2.0], falloff="gltf"), [4, 0.25], rtol=1e-6)


def test_spot_factor_fades_linearly_in_cosine():
    spot = lp.Light.spot((0, 1, 0), (0, -1, 0), outer_angle=60, inner_angle=30)
    cos_inner, cos_outer = math.cos(math.radians(30)), math.cos(math.radians(60))
    # points on the floor at 45°: cos 45° lies in the band
    t = (math.cos(math.radians(45)) - cos_outer) / (cos_inner - cos_outer)
    points = np.array([[0, 0, 0], [1, 0, 0], [3, 0, 0]])  # 0°, 45°, 71.6°
    np.testing.assert_allclose(lp.spot_factor(spot, points), [1, t, 0], rtol=1e-5)
    np.testing.assert_allclose(lp.spot_factor(spot, points, falloff="gltf"), [1, t * t, 0], rtol=1e-5)
    assert lp.spot_factor(lp.Light.point((0, 1, 0)), points).tolist() == [1, 1, 1]
    with pytest.raises(lp.InputError, match=r"points must have shape \(\.\.\., 3\); got \(4, 2\)"):
        lp.spot_factor(spot, np.zeros((4, 2)))


def test_light_factor_is_distance_times_spot():
    spot = lp.Light.spot((0, 2, 0), (0, -1, 0), outer_angle=60, inner_angle=30, attenuation=(1, 0.5, 0))
    points = np.array([[0.0, 0, 0], [1.5, 0, 0], [5, 0, 0]])
    d = np.linalg.norm(points - [0, 2, 0], axis=1)
    cosine = 2 / d  # the angle from the axis, straight down
    t = np.clip((cosine - math.cos(math.radians(60))) / (math.cos(math.radians(30)) - math.cos(math.radians(60))), 0, 1)
    np.testing.assert_allclose(lp.light_factor(spot, points), np.minimum(1, 1 / (1 + 0.5 * d)) * t, rtol=1e-5)
    with pytest.raises(lp.InputError, match=r"distances\[1\] is -1: distances are finite and ≥ 0"):
        lp.distance_factor(spot, [0.0, -1.0])


def test_shade_is_blinn_phong_as_the_lecture_writes_it():
    # One point light straight above a floor point, the eye above too: N·L = N·H = 1.
    light = lp.Light.point((0, 2, 0), color=(1, 0.5, 0.25), attenuation=(1, 0, 0.25))  # f(2) = 1 / (1 + 1) = 0.5
    material = lp.Material(base_color=(0.8, 0.8, 0.8), specular_color=(0.5, 0.5, 0.5), shininess=16)
    rgb = lp.shade([[0, 0, 0]], [0, 1, 0], eye=(0, 5, 0), material=material, lights=[light], ambient=(0.1, 0.1, 0.1))
    colour = np.array([1, 0.5, 0.25])
    expected = 0.1 * 0.8 + 0.5 * colour * 0.8 + 0.5 * colour * 0.5  # ambient·base + k·c·(N·L)·base + k·c·(N·H)^s·spec
    np.testing.assert_allclose(rgb[0], expected, rtol=1e-5)
    # A numpy Blinn-Phong over a grid of floor points, written here from docs/lighting-model.md.
    xs = np.stack(np.meshgrid(np.linspace(-2, 2, 9), [0.0], np.linspace(-2, 2, 9)), -1).reshape(-1, 3)
    L = np.array([0, 2, 0]) - xs
    d = np.linalg.norm(L, axis=1, keepdims=True)
    L /= d
    V = np.array([0, 5, 0]) - xs
    V /= np.linalg.norm(V, axis=1, keepdims=True)
    H = (L + V) / np.linalg.norm(L + V, axis=1, keepdims=True)
    k = np.minimum(1, 1 / (1 + 0.25 * d * d))
    diffuse = k * np.maximum(L[:, 1:2], 0) * colour
    specular = k * np.maximum(H[:, 1:2], 0) ** 16 * colour
    reference = 0.1 * 0.8 + diffuse * 0.8 + specular * 0.5
    np.testing.assert_allclose(lp.shade(xs, [0, 1, 0], (0, 5, 0), material, [light], ambient=(0.1, 0.1, 0.1)), reference,
                               rtol=1e-4, atol=1e-6)


def test_shade_is_gltfs_brdf_at_normal_incidence():
    # L = V = N = H, roughness 1 (α = 1): D = 1/π, Vis = 0.5 / (1 + 1) = 1/4, F = F0 = 0.04 (ior 1.5);
    # f = (1 − F) base / π + F Vis D = (0.96 · 0.5 + 0.04 · 0.25) / π; a sun of intensity π: 0.49.
    grey = lp.Material(model="pbr", base_color=(0.5, 0.5, 0.5), metallic=0, roughness=1)
    sun = lp.Light.directional((0, -1, 0), intensity=math.pi)
    np.testing.assert_allclose(lp.shade([[0, 0, 0]], [0, 1, 0], (0, 3, 0), grey, [sun]), [[0.49] * 3], rtol=1e-5)
    metal = lp.Material(model="pbr", base_color=(0.5, 0.5, 0.5), metallic=1, roughness=1)  # f = F_metal Vis D = 0.5 / (4π)
    np.testing.assert_allclose(lp.shade([[0, 0, 0]], [0, 1, 0], (0, 3, 0), metal, [sun]), [[0.125] * 3], rtol=1e-5)


def test_shade_takes_pbr_and_unlit_materials():
    gold = lp.Material(model="pbr", base_color=(1, 0.78, 0.34), metallic=1, roughness=0.3)
    sun = lp.Light.directional((0, -1, 0), intensity=2)
    lit = lp.shade([[0, 0, 0]], [0, 1, 0], (0, 3, 0), gold, [sun])
    dark = lp.shade([[0, 0, 0]], [0, -1, 0], (0, 3, 0), gold, [sun])  # facing away
    assert (lit > 0.1).all() and (dark == 0).all()
    unlit = lp.Material(model="unlit", base_color=(0.2, 0.4, 0.6))
    np.testing.assert_allclose(lp.shade([[0, 0, 0]], [0, 1, 0], (0, 3, 0), unlit, []), [[0.2, 0.4, 0.6]], rtol=1e-6)
