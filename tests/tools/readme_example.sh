#!/usr/bin/env bash
# readme_example.sh BUILD_DIR SOURCE_DIR WORK: the README's "Using the library" program, taken
# from the README itself (the ```cpp block after "<!-- readme-example: quad -->"), built against
# the installed package as a user's project would, run, and its picture checked.
set -euo pipefail
build_dir=$1 source_dir=$2 work=$3
rm -rf "$work" && mkdir -p "$work/project"
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
python3 - "$source_dir/README.md" "$work/project/main.cpp" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
m = re.search(r'<!-- readme-example: quad -->\n```cpp\n(.*?)\n```', text, re.S)
assert m, 'README.md has no "<!-- readme-example: quad -->" ```cpp block'
open(sys.argv[2], 'w').write(m.group(1) + '\n')
PY
cat > "$work/project/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.25)
project(readme_example LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(lightpack REQUIRED COMPONENTS gl)
add_executable(quad main.cpp)
target_link_libraries(quad PRIVATE lightpack::gl)
CMAKE
cmake -S "$work/project" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build"
mkdir -p "$work/run" && (cd "$work/run" && "$work/build/quad")
python3 "$(dirname "$0")/png_tools.py" lit "$work/run/quad.png"
