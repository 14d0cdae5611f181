#!/usr/bin/env bash
# package_components.sh BUILD_DIR WORK: find_package(lightpack COMPONENTS core) needs only core's
# libraries. With libepoxy hidden from pkg-config and GLFW from find_package, a core-only
# project configures, builds and runs, and asking for gl fails with a message naming what it lacks.
set -euo pipefail
build_dir=$1 work=$2
rm -rf "$work" && mkdir -p "$work/core" "$work/gl" "$work/pkgconfig"
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
# A pkg-config path holding core's pkg-config libraries alone: epoxy (and everything else) is not there.
for module in stb libturbojpeg libwebp; do
  cp "$(pkg-config --variable=pcfiledir "$module")/$module.pc" "$work/pkgconfig/"
done
hidden=(-DCMAKE_DISABLE_FIND_PACKAGE_glfw3=ON -DCMAKE_PREFIX_PATH="$work/prefix")

cat > "$work/core/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.25)
project(core_only LANGUAGES CXX)
find_package(lightpack REQUIRED COMPONENTS core)
if(TARGET lightpack::gl)
  message(FATAL_ERROR "COMPONENTS core loaded lightpack::gl")
endif()
add_executable(core_only main.cpp)
target_link_libraries(core_only PRIVATE lightpack::core)
CMAKE
cat > "$work/core/main.cpp" <<'CPP'
// The lecture's attenuation at d = 2 for A = (1, 0, 2): 1 / (2 (2 * 2 + 0) + 1) = 1/9.
#include <lightpack/light.hpp>
#include <cstdio>
int main() {
  const float f = lightpack::attenuationAt({1, 0, 2}, 2.0f);
  std::printf("%.6f\n", f);
  return f > 0.1111f && f < 0.1112f ? 0 : 1;
}
CPP
PKG_CONFIG_LIBDIR="$work/pkgconfig" cmake -S "$work/core" -B "$work/core/build" -G Ninja "${hidden[@]}" >/dev/null
cmake --build "$work/core/build" >/dev/null
"$work/core/build/core_only"

sed -e 's/COMPONENTS core/COMPONENTS gl/' -e '/TARGET lightpack::gl/,/endif()/d' -e 's/lightpack::core)/lightpack::gl)/' \
    "$work/core/CMakeLists.txt" > "$work/gl/CMakeLists.txt"
cp "$work/core/main.cpp" "$work/gl/"
if PKG_CONFIG_LIBDIR="$work/pkgconfig" cmake -S "$work/gl" -B "$work/gl/build" -G Ninja "${hidden[@]}" \
     > "$work/gl/configure.log" 2>&1; then
  echo "COMPONENTS gl configured with libepoxy and GLFW hidden" >&2
  exit 1
fi
# CMake wraps the message: join the lines before looking for it.
tr -s ' \n' '  ' < "$work/gl/configure.log" |
  grep -q "lightpack::gl needs libepoxy (pkg-config epoxy, libepoxy-dev), which was not found" || {
  cat "$work/gl/configure.log" >&2
  exit 1
}
echo "core-only package: configures, builds and runs without libepoxy or GLFW; gl says what it lacks"
