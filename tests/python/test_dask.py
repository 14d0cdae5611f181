"""examples/python/dask_batch.py on a 2-worker local cluster renders every view of every scene,
each PNG as lightpack render draws it, and lists them in its manifest."""
import json
import os
import subprocess
import sys

import numpy as np

import lightpack as lp
from conftest import EXAMPLES, SOURCE, run_cli


def test_the_dask_example_renders_its_images(tmp_path, lightpack_exe):
    scenes = [EXAMPLES / "four-lights.json", EXAMPLES / "spotlights.json"]
    done = subprocess.run([sys.executable, SOURCE / "examples/python/dask_batch.py", *scenes, "--views", "3",
                           "--size", "80x60", "--workers", "2", "--out", tmp_path / "out"],
                          capture_output=True, text=True, timeout=300, env=dict(os.environ))
    assert done.returncode == 0, done.stderr
    assert "rendered 6 images" in done.stdout
    lines = [json.loads(line) for line in (tmp_path / "out" / "manifest.jsonl").read_text().splitlines()]
    assert sorted((os.path.basename(l["output"]), l["view"]) for l in lines) == sorted(
        (f"{s.stem}-{v:03d}.png", v) for s in scenes for v in range(3))
    assert all(os.path.getsize(l["output"]) > 0 for l in lines)
    # view 0 is the scene's own camera: the PNG lightpack render writes
    cli = run_cli(lightpack_exe, "render", scenes[0], "-o", tmp_path / "cli.png", "--size", "80x60")
    assert cli.returncode == 0, cli.stderr
    np.testing.assert_array_equal(lp.read_image(tmp_path / "out" / "four-lights-000.png"), lp.read_image(tmp_path / "cli.png"))
    turned = lp.read_image(tmp_path / "out" / "four-lights-001.png")
    assert np.abs(turned - lp.read_image(tmp_path / "cli.png")).max() > 0.1


def test_a_bad_scene_fails_its_own_lines_and_the_rest_render(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"lights": [{"type": "point", "position": [0, 1, 0], "intensity": -1}]}')
    done = subprocess.run([sys.executable, SOURCE / "examples/python/dask_batch.py", EXAMPLES / "sun.json", bad,
                           "--size", "40x30", "--workers", "1", "--out", tmp_path / "out"],
                          capture_output=True, text=True, timeout=300, env=dict(os.environ))
    assert done.returncode == 1 and "rendered 1 images" in done.stdout and "; 1 failed" in done.stdout, done.stdout + done.stderr
    assert "intensity" in done.stderr
    lines = [json.loads(line) for line in (tmp_path / "out" / "manifest.jsonl").read_text().splitlines()]
    assert ["error" in line for line in lines] == [False, True]
    usage = subprocess.run([sys.executable, SOURCE / "examples/python/dask_batch.py", EXAMPLES / "sun.json", "--size", "320",
                            "--out", tmp_path / "o"], capture_output=True, text=True, timeout=60)
    assert usage.returncode == 2 and "is not WxH" in usage.stderr
