"""Renders through Python equal lightpack render's of the same scene (its PFM within 1e-6 here,
its PNG within 1/255), edits show, and a renderer reused across scenes draws each as a fresh one."""
import os
import subprocess
import sys

import numpy as np
import pytest

import lightpack as lp
from conftest import EXAMPLES, run_cli
from test_scene import copy_example

SIZE = (160, 120)


def cli_render(exe, scene, out, *extra):
    done = run_cli(exe, "render", scene, "-o", out, "--size", f"{SIZE[0]}x{SIZE[1]}", *extra)
    assert done.returncode == 0, done.stderr
    return lp.read_image(out)


@pytest.mark.parametrize("name", ["four-lights.json", "spotlights.json", "materials.json", "showcase.glb"])
def test_a_render_equals_lightpack_renders(name, renderer, lightpack_exe, tmp_path):
    scene = lp.Scene.load(EXAMPLES / name)
    linear = renderer.render(scene)
    assert linear.shape == (SIZE[1], SIZE[0], 3) and linear.dtype == np.float32
    expected = cli_render(lightpack_exe, EXAMPLES / name, tmp_path / "cli.pfm")[..., :3]
    np.testing.assert_allclose(linear, expected, atol=1e-6)
    srgb = renderer.render(scene, dtype="uint8")
    assert srgb.dtype == np.uint8
    png = cli_render(lightpack_exe, EXAMPLES / name, tmp_path / "cli.png")[..., :3]
    assert np.abs(srgb / 255.0 - png).max() <= 1 / 255 + 1e-6


def test_edits_render_as_the_saved_file_does(renderer, lightpack_exe, tmp_path):
    scene = lp.Scene.load(copy_example(tmp_path / "in"))
    before = renderer.render(scene)
    scene.lights[0].intensity = 8
    scene.lights.append(lp.Light.spot((0, 4, 0), (0, -1, 0), outer_angle=25, inner_angle=15, color=(1, 1, 0.8)))
    scene.materials["white"].base_color = (0.2, 0.6, 0.9)
    scene.camera.fov_y = 35
    after = renderer.render(scene)  # the same renderer, its lights and materials replaced
    assert np.abs(after - before).max() > 0.1
    scene.save(tmp_path / "edited.json")  # the folder above: its texture paths are rebased
    expected = cli_render(lightpack_exe, tmp_path / "edited.json", tmp_path / "edited.pfm")[..., :3]
    np.testing.assert_allclose(after, expected, atol=1e-6)
    np.testing.assert_allclose(lp.Renderer(*SIZE).render(scene), after, atol=1e-6)  # a fresh renderer agrees


def test_one_renderer_across_scenes_draws_each_as_new(renderer):
    four = lp.Scene.load(EXAMPLES / "four-lights.json")
    spots = lp.Scene.load(EXAMPLES / "spotlights.json")
    first = renderer.render(four)
    other = renderer.render(spots)
    again = renderer.render(four)
    assert np.abs(first - other).max() > 0.1
    np.testing.assert_array_equal(first, again)


def test_camera_alpha_and_options(renderer):
    scene = lp.Scene.load(EXAMPLES / "four-lights.json")
    top = lp.Camera(position=(0, 12, 0.01), target=(0, 0, 0), fov_y=60)
    assert np.abs(renderer.render(scene, top) - renderer.render(scene)).max() > 0.1
    rgba = renderer.render(scene, alpha=True, dtype="uint8")
    assert rgba.shape == (SIZE[1], SIZE[0], 4) and (rgba[..., 3] == 255).all()
    dark = lp.Scene.from_json('{"objects": [{"mesh": "sphere"}]}')
    assert renderer.render(dark, default_lights=False).max() == 0
    with pytest.warns(UserWarning, match="no lights and no ambient light; lit by the default rig"):
        assert renderer.render(dark).max() > 0.1  # lightpack render's default rig
    with pytest.raises(lp.InputError, match='dtype "float64"'):
        renderer.render(scene, dtype="float64")
    with pytest.raises(lp.InputError, match="camera: "):
        renderer.render(scene, lp.Camera(position=(0, 0, 0), target=(0, 0, 0)))
    scene.lights[0].intensity = -2
    scene.materials["white"].shininess = -1
    with pytest.raises(lp.InputError, match=r'light 0: intensity(.|\n)*materials\["white"\]: shininess'):
        renderer.render(scene)  # every problem at once, in the scene file's words
    with pytest.raises(lp.InputError, match="each side must be 1 to 32768"):
        lp.Renderer(0, 10)
    with pytest.raises(lp.InputError, match="sample"):
        lp.Renderer(8, 8, samples=3)
    assert renderer.info["renderer"] and renderer.info["programs"] > 0


def test_no_opengl_is_a_context_error():
    code = "import lightpack\ntry:\n    lightpack.Renderer(8, 8)\nexcept lightpack.ContextError as e:\n" \
           "    assert isinstance(e, RuntimeError); print('ContextError:', e)\n"
    env = dict(os.environ, MESA_GL_VERSION_OVERRIDE="3.1")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "ContextError:" in done.stdout and "3.3" in done.stdout


def test_bench_is_a_dict_of_frame_times(renderer):
    result = lp.Renderer(64, 48, renderer="clustered").bench(lp.Scene.load(EXAMPLES / "four-lights.json"), frames=3, warmup=1)
    assert result["renderer"] == "clustered" and result["frames"] == 3 and (result["width"], result["height"]) == (64, 48)
    assert 0 < result["min_ms"] <= result["median_ms"] <= result["max_ms"]
    assert result["light_indices"] > 0  # the clustered renderer assigned the four lights to clusters
    with pytest.raises(lp.InputError, match="frames 0 must be"):
        renderer.bench(lp.Scene.load(EXAMPLES / "four-lights.json"), frames=0)


def test_renderers_on_other_threads_and_side_by_side_each_draw_the_environment(lightpack_exe, tmp_path):
    import threading
    scene = lp.Scene.load(EXAMPLES / "materials.json")  # lit by the neutral studio environment
    assert scene.environment == "neutral"
    expected = cli_render(lightpack_exe, EXAMPLES / "materials.json", tmp_path / "cli.pfm")[..., :3]
    first, second = lp.Renderer(*SIZE), lp.Renderer(*SIZE)  # two contexts: the maps of each are its own
    np.testing.assert_allclose(first.render(scene), expected, atol=1e-6)
    np.testing.assert_allclose(second.render(scene), expected, atol=1e-6)
    results = []
    threads = [threading.Thread(target=lambda: results.append(first.render(scene))) for _ in range(2)]
    threads.append(threading.Thread(target=lambda: results.append(lp.Renderer(*SIZE).render(scene))))
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert len(results) == 3
    for image in results:  # one renderer used from two threads in turn, and one made on a thread
        np.testing.assert_allclose(image, expected, atol=1e-6)


def test_render_file_writes_the_tools_bytes(lightpack_exe, tmp_path):
    renderer = lp.Renderer(*SIZE)
    for name in ("four-lights.json", "showcase.glb"):
        for extension in (".png", ".pfm"):
            renderer.render_file(lp.Scene.load(EXAMPLES / name), tmp_path / f"py{extension}")
            cli_render(lightpack_exe, EXAMPLES / name, tmp_path / f"cli{extension}")
            assert (tmp_path / f"py{extension}").read_bytes() == (tmp_path / f"cli{extension}").read_bytes(), name


def test_a_kept_forward_renderer_takes_more_lights(lightpack_exe, tmp_path):
    scene = lp.Scene.load(copy_example(tmp_path / "in"))
    renderer = lp.Renderer(*SIZE, renderer="forward")
    renderer.render(scene)
    for i in range(8):
        scene.lights.append(lp.Light.point((i - 4, 1, 0), intensity=0.5, attenuation=(1, 0, 1)))
    twelve = renderer.render(scene)  # more than the 8 its arrays held: it is made again
    scene.save(tmp_path / "twelve.json")
    expected = cli_render(lightpack_exe, tmp_path / "twelve.json", tmp_path / "twelve.pfm", "--renderer", "forward")[..., :3]
    np.testing.assert_allclose(twelve, expected, atol=1e-6)


def test_close_and_the_context_manager():
    scene = lp.Scene.load(EXAMPLES / "four-lights.json")
    with lp.Renderer(32, 24) as renderer:
        assert (renderer.width, renderer.height) == (32, 24)
        assert renderer.render(scene, dtype=np.uint8).dtype == np.uint8  # numpy dtypes too
    assert "(closed)" in repr(renderer)
    with pytest.raises(lp.InputError, match="the Renderer is closed"):
        renderer.render(scene)
    renderer.close()  # twice is harmless


def test_a_transparent_background_is_the_pngs_straight_alpha(renderer, lightpack_exe, tmp_path):
    scene = lp.Scene.load(EXAMPLES / "environment.json")
    scene.background = "none"
    rgba = renderer.render(scene, dtype="uint8", alpha=True)
    png = cli_render(lightpack_exe, EXAMPLES / "environment.json", tmp_path / "cli.png", "--background", "none")
    assert (rgba[..., 3] == 0).any() and (rgba[..., 3] == 255).any()
    assert np.abs(rgba / 255.0 - png).max() <= 1 / 255 + 1e-6  # edge pixels included
