# A program with its own mesh and shaders, lit by a thousand lights through gl::ClusteredLights,
# built against the installed package:
#   cmake -B build -DCMAKE_PREFIX_PATH=/where/lightpack/is/installed && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(lightpack_embed_many_lights LANGUAGES C CXX)
find_package(lightpack 0.1 REQUIRED COMPONENTS gl)
add_executable(embed-many-lights main.cpp)
target_link_libraries(embed-many-lights PRIVATE lightpack::gl)
target_compile_definitions(embed-many-lights PRIVATE EMBED_SHADER_DIR="${CMAKE_CURRENT_SOURCE_DIR}/shaders")
