"""Scenes from Python: load, edit in place, save with the minimal diff, convert; errors carry the
tool's messages."""
import json
import shutil

import pytest

import lightpack as lp
from conftest import EXAMPLES, run_cli


def copy_example(folder, name="four-lights.json"):
    """An example and the files it names, copied into `folder` where a test may write."""
    folder.mkdir(exist_ok=True)
    for item in (name, "textures", "models"):
        source = EXAMPLES / item
        (shutil.copytree if source.is_dir() else shutil.copy)(source, folder / item)
    return folder / name


@pytest.fixture
def four_lights(tmp_path):
    return copy_example(tmp_path / "in")


def test_load_gives_the_files_lights_materials_and_camera(four_lights):
    scene = lp.Scene.load(four_lights)
    assert len(scene.lights) == 4 and scene.lights[0].color == pytest.approx((1, 0.12, 0.08))
    assert sorted(scene.materials) == ["brick", "floor", "white"]
    assert scene.materials["white"].shininess == 64
    assert scene.camera.position == (0, 5.5, 9)
    assert scene.ambient == pytest.approx((0.03, 0.03, 0.03))
    assert [o["mesh"] for o in scene.objects] == ["plane", "sphere", "cube", "models/torus.obj"]
    assert "4 lights, 4 objects, 3 materials" in repr(scene)


def test_items_are_the_scenes_own(four_lights):
    scene = lp.Scene.load(four_lights)
    scene.lights[0].intensity = 7
    scene.materials["floor"].roughness = 0.25
    scene.camera.fov_y = 30
    assert scene.lights[0].intensity == 7 and scene.materials["floor"].roughness == 0.25 and scene.camera.fov_y == 30
    kept = scene.lights[-1]
    scene.lights.append(lp.Light.directional((0, -1, 0), name="sun"))
    del scene.lights[0]
    scene.lights.insert(0, lp.Light.point((0, 3, 0)))
    assert [l.name for l in scene.lights][-1] == "sun" and len(scene.lights) == 5
    scene.lights.clear()
    kept.intensity = 4  # a light held after the list changed stays a valid object
    assert kept.intensity == 4 and len(scene.lights) == 0
    scene.lights = [kept]
    assert scene.lights[0] is kept  # the same object, not a copy
    other = lp.Scene.load(four_lights)
    other.lights = [kept]
    kept.intensity = 5  # one light in two scenes
    assert scene.lights[0].intensity == other.lights[0].intensity == 5
    with pytest.raises(IndexError):
        scene.lights[3]
    with pytest.raises(KeyError, match='no material "flor" \\(did you mean "floor"\\?\\)'):
        scene.materials["flor"]


def test_save_changes_only_what_was_edited(four_lights):
    before = four_lights.read_text().splitlines()
    scene = lp.Scene.load(four_lights)
    scene.lights[1].intensity = 5
    scene.save(four_lights)
    after = four_lights.read_text().splitlines()
    changed = [(a, b) for a, b in zip(before, after) if a != b]
    assert len(before) == len(after) and len(changed) == 1
    assert '"intensity": 5' in changed[0][1] and '"intensity": 3' in changed[0][0]
    assert lp.Scene.load(four_lights).lights[1].intensity == 5


def test_save_elsewhere_rebases_the_paths(four_lights, tmp_path):
    lp.Scene.load(four_lights).save(tmp_path / "copy.json")  # the folder above: paths gain "in/"
    copy = json.loads((tmp_path / "copy.json").read_text())
    assert copy["materials"]["floor"]["texture"] == "in/textures/checker.png"
    assert len(lp.Scene.load(tmp_path / "copy.json").lights) == 4
    (tmp_path / "in" / "sub").mkdir()
    with pytest.raises(lp.InputError, match="would have to leave the folder"):  # nothing is written
        lp.Scene.load(four_lights).save(tmp_path / "in" / "sub" / "copy.json")
    assert not (tmp_path / "in" / "sub" / "copy.json").exists()


def test_from_json_and_to_json():
    scene = lp.Scene.from_json('{"lights": [{"type": "point", "position": [0, 2, 0]}], '
                               '"objects": [{"mesh": "sphere"}]}')
    assert len(scene.lights) == 1 and scene.lights[0].position == (0, 2, 0)
    assert json.loads(scene.to_json())["lights"][0]["position"] == [0, 2, 0]


def test_convert_and_gltf_save_round_trip(four_lights, tmp_path, lightpack_exe):
    warnings = lp.convert(four_lights, tmp_path / "four.glb")
    assert any("attenuation" in w for w in warnings)  # glTF keeps only the quadratic term
    scene = lp.Scene.load(tmp_path / "four.glb")
    assert len(scene.lights) == 4
    scene.lights[0].intensity = 9
    with pytest.warns(UserWarning):
        scene.save(tmp_path / "edited.glb")
    assert lp.Scene.load(tmp_path / "edited.glb").lights[0].intensity == pytest.approx(9)
    assert run_cli(lightpack_exe, "validate", tmp_path / "edited.glb").returncode == 0
    with pytest.raises(lp.InputError, match="a glTF scene saves as .gltf or .glb"):
        scene.save(tmp_path / "edited.json")


def test_errors_carry_the_tools_messages(tmp_path, lightpack_exe):
    bad = tmp_path / "bad.json"
    bad.write_text('{"lights": [{"type": "point", "position": [0, 1, 0], "intensity": -2}]}')
    with pytest.raises(lp.InputError) as caught:
        lp.Scene.load(bad)
    cli = run_cli(lightpack_exe, "validate", bad)
    assert cli.returncode == 1
    assert str(caught.value).splitlines()[-1].split(": ", 1)[-1] in cli.stdout + cli.stderr
    assert isinstance(caught.value, ValueError) and isinstance(caught.value, lp.Error)
    truncated = tmp_path / "truncated.json"
    truncated.write_text('{"lights": [\n  {"type": "point",\n')
    with pytest.raises(lp.InputError, match=r"truncated\.json:3:1"):
        lp.Scene.load(truncated)
    with pytest.raises(lp.InputError, match="no such scene file"):
        lp.Scene.load(tmp_path / "missing.json")
    scene = lp.Scene.from_json('{"objects": [{"mesh": "cube"}]}')
    with pytest.raises(lp.InputError, match="exposure"):
        scene.exposure = float("nan")
    with pytest.raises(lp.InputError, match='tone_map "filmic" is not one of'):
        scene.tone_map = "filmic"
    with pytest.raises(lp.InputError, match="has no environment"):
        scene.environment_intensity = 2


def test_light_list_behaves_as_a_list(four_lights):
    scene = lp.Scene.load(four_lights)
    first, last = scene.lights[0], scene.lights[-1]
    assert scene.lights[1:3] == list(scene.lights)[1:3] and len(scene.lights[::2]) == 2
    assert scene.lights == list(scene.lights) and first in scene.lights
    assert scene.lights.pop() is last and len(scene.lights) == 3
    scene.lights.extend([last, lp.Light.point((0, 1, 0))])
    assert scene.lights.index(last) == 3
    scene.lights.remove(last)
    scene.lights.insert(100, last)  # clamped, as list.insert does
    assert scene.lights[-1] is last
    with pytest.raises(IndexError, match="light index -9 is out of range for 5 lights"):
        scene.lights[-9]
    with pytest.raises(ValueError):
        scene.lights.remove(lp.Light.directional((1, -1, 0)))
    for bad in (lambda: scene.lights.append(None), lambda: setattr(scene, "lights", [None]),
                lambda: lp.pack([None]), lambda: setattr(scene, "camera", None)):
        with pytest.raises(TypeError):  # None is refused, never a crash
            bad()
    assert scene.materials.get("nope") is None and len(scene.materials.values()) == 3 and 1 not in scene.materials


def test_values_read_back_as_written_and_copies_are_their_own(four_lights):
    import copy
    import pickle
    scene = lp.Scene.load(four_lights)
    assert scene.ambient == (0.03, 0.03, 0.03)  # not 0.029999999329447746
    assert scene.environment is None and scene.environment_intensity is None and scene.background is None
    twin = copy.deepcopy(scene)
    twin.lights[0].intensity = 11
    twin.materials["white"].roughness = 0.9
    twin.camera.fov_y = 20
    assert scene.lights[0].intensity == 3 and scene.materials["white"].roughness == 0.5 and scene.camera.fov_y == 45
    light = lp.Light.spot((1, 2, 3), (0, -1, 0), outer_angle=30, inner_angle=20, range=9, name="key")
    camera = lp.Camera(type="orthographic", height=4, position=(0, 5, 5), name="top")
    assert pickle.loads(pickle.dumps(light)) == light and pickle.loads(pickle.dumps(camera)) == camera
    material = lp.Material(model="pbr", emissive=(1, 0, 0), clearcoat=0.5)
    assert material.emissive == (1, 0, 0) and material.clearcoat == 0.5 and material == material.copy()
    with pytest.raises(TypeError, match="unexpected keyword argument 'roughnes'"):
        lp.Material(roughnes=0.2)


def test_what_a_save_refuses_leaves_no_file(four_lights, tmp_path):
    scene = lp.Scene.load(four_lights)
    scene.lights[0].intensity = -2
    scene.materials["white"].shininess = -1
    with pytest.raises(lp.InputError, match=r'light 0: intensity(.|\n)*materials\["white"\]: shininess'):
        scene.save(tmp_path / "bad.json")
    scene.lights[0].intensity = 1
    scene.materials["white"].shininess = 8
    with pytest.raises(lp.InputError, match="a scene saves as .json"):
        scene.save(tmp_path / "scene.yaml")
    with pytest.raises(lp.InputError, match="must be finite and ≥ 0"):
        scene.ambient = (-1, 0, 0)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["in"]  # nothing written beside it
    glb = lp.Scene.load(EXAMPLES / "showcase.glb")
    with pytest.raises(lp.InputError, match="a glTF scene has no scene-file text"):
        glb.to_json()
    with pytest.raises(lp.InputError, match='shading "unlit" must be'):
        lp.Scene.load(EXAMPLES / "showcase.glb", shading="unlit")
    png_as_json = tmp_path / "in" / "png.json"
    png_as_json.write_bytes((tmp_path / "in" / "textures" / "checker.png").read_bytes())
    with pytest.raises(lp.InputError, match=r"png\.json:1:1: syntax error.*last read: '\\x89'"):  # bytes that are not UTF-8, escaped
        lp.Scene.load(png_as_json)
