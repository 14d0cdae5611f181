"""The README's Python example, taken from README.md itself and run as it is (in a folder with
the examples), prints what the README says it prints and writes its PNG."""
import os
import re
import subprocess
import sys

from conftest import EXAMPLES, SOURCE


def readme_example():
    text = (SOURCE / "README.md").read_text()
    block = re.search(r"<!-- readme-example: python -->\n```python\n(.*?)```", text, re.S)
    assert block, 'README.md has no "<!-- readme-example: python -->" ```python block'
    said = re.search(r"It prints `(.*?)` and `(.*?)`", text[block.end():])
    assert said, "the README says what the example prints"
    return block.group(1), [said.group(1), said.group(2)]


def test_the_readme_example_runs_and_prints_what_the_readme_says(tmp_path):
    code, expected = readme_example()
    (tmp_path / "example.py").write_text(code)
    os.symlink(EXAMPLES, tmp_path / "examples")
    done = subprocess.run([sys.executable, "example.py"], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stdout.splitlines() == expected
    assert (tmp_path / "four-lights-python.png").stat().st_size > 0
