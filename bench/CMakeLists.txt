# The benchmark's scene, shared by `lightpack bench` and the tests that compare renderers on it.
# Not part of the installed library: it is a fixture, not an API.
add_library(lightpack_bench_scene STATIC grid_scene.cpp)
target_include_directories(lightpack_bench_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lightpack_bench_scene PUBLIC lightpack::core PRIVATE lightpack_warnings)

# MikkTSpace tangents' time on a large mesh (docs/scene-format.md#tangents).
add_executable(lightpack_bench_tangents tangents.cpp)
target_link_libraries(lightpack_bench_tangents PRIVATE lightpack::core lightpack_warnings)
