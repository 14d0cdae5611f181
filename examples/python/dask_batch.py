#!/usr/bin/python3
"""Render scenes × views with lightpack on a Dask cluster: one lightpack.Renderer per worker
process, reused across its tasks; PNGs and a JSON-lines manifest (docs/python.md#batches-with-dask).

    examples/python/dask_batch.py examples/*.json --views 8 --out renders --workers 2
    examples/python/dask_batch.py SCENES... --out DIR --scheduler tcp://host:8786   # a running cluster

View 0 is the scene's own camera; views 1..N-1 turn it about the vertical axis through its
target (a turntable). llvmpipe starts a thread per core in every process, so each local worker
gets LP_NUM_THREADS = cores / workers; on a real cluster start the workers with it set.
"""
import argparse
import json
import math
import os
import pathlib
import sys
import threading
import time

import lightpack


def turned(camera, view, views):
    """The scene's camera turned by view / views of a full circle about +Y through its target."""
    out = camera.copy()
    angle = 2 * math.pi * view / views
    (px, py, pz), (tx, _, tz) = camera.position, camera.target
    dx, dz = px - tx, pz - tz
    out.position = (tx + dx * math.cos(angle) + dz * math.sin(angle), py, tz - dx * math.sin(angle) + dz * math.cos(angle))
    return out


def worker_state(size):
    """This worker's renderer (its context and compiled programs) and the scenes it loaded, kept on
    the Dask worker so a scene's meshes and textures are read and uploaded once per worker, not
    once per view (a global of this script would not do: Dask sends the task function by value).
    A worker with several threads shares them: the Renderer draws one picture at a time."""
    from distributed import get_worker
    worker = get_worker()
    with worker.__dict__.setdefault("lightpack_lock", threading.Lock()):  # setdefault is atomic
        if not hasattr(worker, "lightpack_state"):
            worker.lightpack_state = (lightpack.Renderer(*size), {})
        return worker.lightpack_state


def render_view(scene_path, view, views, output, size):
    """One task: renders view `view` of the scene into `output`; returns its manifest line (with
    "error" instead of "ms" when lightpack refused the scene: the batch goes on)."""
    start = time.perf_counter()
    line = {"scene": scene_path, "view": view, "output": output, "worker": os.getpid()}
    try:
        renderer, scenes = worker_state(size)
        if scene_path not in scenes:
            scenes[scene_path] = lightpack.Scene.load(scene_path)
        scene = scenes[scene_path]
        renderer.render_file(scene, output, turned(scene.camera, view, views))
    except lightpack.Error as error:
        return {**line, "error": str(error)}
    return {**line, "ms": round(1000 * (time.perf_counter() - start), 1)}


def jobs(scenes, views, out):
    for scene in scenes:
        stem = pathlib.Path(scene).stem
        for view in range(views):
            yield scene, view, str(pathlib.Path(out) / f"{stem}-{view:03d}.png")


def client_for(args):
    """A client of the scheduler named, or of a local cluster of args.workers processes."""
    from distributed import Client, LocalCluster
    if args.scheduler:
        return Client(args.scheduler), None
    threads = max(1, (os.cpu_count() or 1) // args.workers)
    cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None,
                           env={"LP_NUM_THREADS": str(threads)})
    return Client(cluster), cluster


def size_of(text):
    """"320x240" -> (320, 240), for argparse."""
    try:
        width, height = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not WxH (320x240)") from None
    if not (0 < width <= 32768 and 0 < height <= 32768):
        raise argparse.ArgumentTypeError(f"{text}: each side must be 1 to 32768")
    return width, height


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scenes", nargs="+", help="scene files (.json, .gltf, .glb)")
    parser.add_argument("--out", required=True, help="folder for the PNGs and manifest.jsonl")
    parser.add_argument("--views", type=int, default=1, help="views per scene on a turntable (default 1: the scene's camera)")
    parser.add_argument("--size", type=size_of, default=(320, 240), help="WxH (default 320x240)")
    parser.add_argument("--workers", type=int, default=2, help="local worker processes (default 2)")
    parser.add_argument("--scheduler", help="a running Dask scheduler's address instead of a local cluster")
    args = parser.parse_args(argv)
    missing = [s for s in args.scenes if not os.path.isfile(s)]
    if missing:
        parser.error(f"no such scene file: {', '.join(missing)}")
    size = args.size
    pathlib.Path(args.out).mkdir(parents=True, exist_ok=True)
    scenes = [str(pathlib.Path(s).resolve()) for s in args.scenes]  # workers may run elsewhere

    client, cluster = client_for(args)
    try:
        client.run(lambda: None)  # wait for the workers before the clock starts
        start = time.perf_counter()
        futures = [client.submit(render_view, s, v, args.views, o, size, pure=False) for s, v, o in jobs(scenes, args.views, args.out)]
        lines = client.gather(futures)
        seconds = time.perf_counter() - start
    finally:
        client.close()
        if cluster:
            cluster.close()
    with open(pathlib.Path(args.out) / "manifest.jsonl", "w") as manifest:
        manifest.writelines(json.dumps(line) + "\n" for line in lines)
    workers = len({line["worker"] for line in lines})
    failed = [line for line in lines if "error" in line]
    for line in failed:
        print(f"{line['output']}: {line['error']}", file=sys.stderr)
    done = len(lines) - len(failed)
    print(f"rendered {done} images in {seconds:.2f} s ({done / seconds:.2f} images/s) on {workers} worker(s)"
          + (f"; {len(failed)} failed" if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
