#!/usr/bin/env bash
# readme_example.sh BUILD_DIR SOURCE_DIR WORK: the README's programs, taken from the README itself
# (each ```cpp block after "<!-- readme-example: NAME -->": quad, many), built against the
# installed package as a user's project would, run, and their pictures checked.
set -euo pipefail
build_dir=$1 source_dir=$2 work=$3
tools=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
for name in quad many; do
  mkdir -p "$work/$name/project" "$work/$name/run"
  python3 - "$source_dir/README.md" "$name" "$work/$name/project/main.cpp" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
m = re.search(r'<!-- readme-example: %s -->\n```cpp\n(.*?)\n```' % sys.argv[2], text, re.S)
assert m, 'README.md has no "<!-- readme-example: %s -->" ```cpp block' % sys.argv[2]
open(sys.argv[3], 'w').write(m.group(1) + '\n')
PY
  cat > "$work/$name/project/CMakeLists.txt" <<CMAKE
cmake_minimum_required(VERSION 3.25)
project(readme_$name LANGUAGES C CXX)
find_package(lightpack REQUIRED COMPONENTS gl)
add_executable($name main.cpp)
target_link_libraries($name PRIVATE lightpack::gl)
CMAKE
  cmake -S "$work/$name/project" -B "$work/$name/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
  cmake --build "$work/$name/build"
  (cd "$work/$name/run" && "$work/$name/build/$name")
done
python3 "$tools/png_tools.py" lit "$work/quad/run/quad.png"
python3 "$tools/png_tools.py" spots "$work/many/run/many.png"
