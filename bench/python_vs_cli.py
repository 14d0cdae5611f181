#!/usr/bin/python3
"""Renders one scene N times at 320x240 through Python and through the lightpack tool; prints
images per second and the ratios, from one run (docs/python.md#speed).

    PYTHONPATH=build/release/python bench/python_vs_cli.py build/release/apps/lightpack/lightpack examples/four-lights.json

  cli-processes   a `lightpack render` process per image (load, context, compile, draw, PNG)
  cli-batch       one `lightpack render SCENE x N -o 'out/{index}.png'` (one context and programs)
  python-files    a new lightpack.Renderer; each image loads the scene and writes the PNG (the batch's work)
  python-arrays   a new Renderer and one loaded Scene; each image a numpy array (no file, no reload)
"""
import os
import subprocess
import sys
import tempfile
import time

import lightpack


def timed(work):
    start = time.perf_counter()
    work()
    return time.perf_counter() - start


def main(exe, scene, count=20, size=(320, 240)):
    out = tempfile.mkdtemp(prefix="lightpack-bench-")
    quiet = dict(stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    flag = ["--size", f"{size[0]}x{size[1]}"]
    seconds = {
        "cli-processes": timed(lambda: [subprocess.run([exe, "render", scene, "-o", f"{out}/p{i}.png", *flag], **quiet)
                                        for i in range(count)]),
        "cli-batch": timed(lambda: subprocess.run([exe, "render", *[scene] * count, "-o", f"{out}/b{{index}}.png", *flag], **quiet)),
    }

    def files():
        renderer = lightpack.Renderer(*size)
        for i in range(count):
            renderer.render_file(lightpack.Scene.load(scene), f"{out}/f{i}.png")

    def arrays():
        renderer, loaded = lightpack.Renderer(*size), lightpack.Scene.load(scene)
        for _ in range(count):
            renderer.render(loaded)

    seconds["python-files"] = timed(files)
    seconds["python-arrays"] = timed(arrays)
    print(f"{count} renders of {os.path.basename(scene)} at {size[0]}x{size[1]}, each way timed whole (the Python "
          "ways with their Renderer's context made and programs compiled)")
    for name, s in seconds.items():
        print(f"  {name:14s} {s:6.2f} s  {count / s:6.1f} images/s  {seconds['cli-processes'] / s:5.1f}x cli-processes"
              f"  {seconds['cli-batch'] / s:5.2f}x cli-batch")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
