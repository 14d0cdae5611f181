# Using lightpack from another project: build against the installed package.
#   cmake -B build -DCMAKE_PREFIX_PATH=/where/lightpack/is/installed && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(lightpack_embed LANGUAGES C CXX)
find_package(lightpack 0.1 REQUIRED)
add_executable(embed main.cpp)
target_link_libraries(embed PRIVATE lightpack::gl)
target_compile_definitions(embed PRIVATE EMBED_SHADER_DIR="${CMAKE_CURRENT_SOURCE_DIR}/shaders")
