"""What the Python tests share: the lightpack executable and the source tree (tests/CMakeLists.txt
sets LIGHTPACK_EXE and LIGHTPACK_SOURCE_DIR; PYTHONPATH points at the built package)."""
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("LIGHTPACK_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
EXAMPLES = SOURCE / "examples"


@pytest.fixture(scope="session")
def lightpack_exe():
    exe = os.environ.get("LIGHTPACK_EXE")
    if not exe:
        pytest.fail("LIGHTPACK_EXE is not set (ctest sets it to the built lightpack)")
    return exe


@pytest.fixture(scope="session")
def renderer():
    import lightpack
    return lightpack.Renderer(160, 120)


def run_cli(exe, *args, env=None):
    """Runs the lightpack tool; returns the finished process (its output as text)."""
    return subprocess.run([exe, *map(str, args)], capture_output=True, text=True, env=env, timeout=300)
