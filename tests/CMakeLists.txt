find_package(GTest REQUIRED)
find_package(nlohmann_json REQUIRED)
include(GoogleTest)

# Unit tests: no OpenGL. They build and run with LIGHTPACK_BUILD_GL=OFF.
add_executable(lightpack_unit_tests
  unit/attenuation_test.cpp
  unit/spotlight_test.cpp
  unit/shading_test.cpp
  unit/validation_test.cpp
  unit/packing_test.cpp
  unit/light_manager_test.cpp
  unit/scene_io_test.cpp
  unit/assets_test.cpp
  unit/clustering_test.cpp
  unit/gltf_test.cpp
  unit/fuzz_regression_test.cpp
  ${PROJECT_SOURCE_DIR}/fuzz/targets.cpp
)
find_program(GLTFPACK gltfpack REQUIRED)
target_compile_definitions(lightpack_unit_tests PRIVATE LIGHTPACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GLTFPACK="${GLTFPACK}")
target_include_directories(lightpack_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
target_link_libraries(lightpack_unit_tests PRIVATE lightpack::core lightpack_bench_scene GTest::gtest_main lightpack_warnings)
gtest_discover_tests(lightpack_unit_tests DISCOVERY_MODE PRE_TEST)
add_test(NAME CoreHasNoOpenGLDependency
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/core_has_no_gl.cmake)

if(NOT LIGHTPACK_BUILD_GL)
  return()
endif()

# GL tests: a real headless EGL context (llvmpipe here), never skipped.
add_executable(lightpack_gl_tests
  gl/gl_test.cpp
  gl/program_gl_test.cpp
  gl/parity_gl_test.cpp
  gl/objects_gl_test.cpp
  gl/clustered_gl_test.cpp
  gl/gltf_gl_test.cpp
  gl/soak_gl_test.cpp
)
target_compile_definitions(lightpack_gl_tests PRIVATE LIGHTPACK_TEST_SHADER_DIR="${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders"
                           LIGHTPACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(lightpack_gl_tests PRIVATE lightpack::gl lightpack_bench_scene GTest::gtest_main lightpack_warnings)
gtest_discover_tests(lightpack_gl_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS gl)

# Every shipped shader, assembled as Program assembles it, passes the reference compiler.
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
add_executable(dump_shaders tools/dump_shaders.cpp)
target_link_libraries(dump_shaders PRIVATE lightpack::gl lightpack_warnings)
add_test(NAME ShippedShadersPassGlslangValidator
         COMMAND ${CMAKE_COMMAND} -DDUMP=$<TARGET_FILE:dump_shaders> -DVALIDATOR=${GLSLANG_VALIDATOR}
                 -DDIR=${CMAKE_CURRENT_BINARY_DIR}/assembled_shaders -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/validate_shaders.cmake)

# Another project builds against the installed package and draws with lightpack's GLSL.
add_test(NAME InstalledPackageExampleBuildsAndRenders
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/embed_example.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/embed_example)
# Label "package": an instrumented (sanitizer) install cannot be linked by a plain consumer.
set_tests_properties(InstalledPackageExampleBuildsAndRenders PROPERTIES LABELS "gl;package" TIMEOUT 300)

# The command line as users run it: bad input, usage errors, goldens, the float reference check.
add_library(run_lightpack STATIC cli/run_lightpack.cpp)
target_compile_definitions(run_lightpack PUBLIC
  LIGHTPACK_EXE="$<TARGET_FILE:lightpack>" LIGHTPACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LIGHTPACK_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
target_link_libraries(run_lightpack PRIVATE lightpack_warnings)
add_dependencies(run_lightpack lightpack)

add_executable(lightpack_cli_tests cli/cli_test.cpp)
find_package(tinyexr REQUIRED)
target_link_libraries(lightpack_cli_tests PRIVATE run_lightpack lightpack::core tinyexr::tinyexr GTest::gtest_main
                      lightpack_warnings)
gtest_discover_tests(lightpack_cli_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS cli)

# The windowed tools under Xvfb (one X server at a time: xvfb-run -a can race for a display).
find_program(XVFB_RUN xvfb-run REQUIRED)
add_executable(lightpack_tool_tests cli/tool_test.cpp)
target_compile_definitions(lightpack_tool_tests PRIVATE XVFB_RUN="${XVFB_RUN}")
target_link_libraries(lightpack_tool_tests PRIVATE run_lightpack lightpack::core nlohmann_json::nlohmann_json
                      GTest::gtest_main lightpack_warnings)
gtest_discover_tests(lightpack_tool_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS tools RESOURCE_LOCK xvfb)

# The Khronos glTF validator (from the npm registry, pinned in tests/gltf/validator) on the
# fixtures and on lightpack's own exports: 0 errors.
find_program(NPM npm REQUIRED)
find_program(NODE node REQUIRED)
add_test(NAME GltfFixturesAndExportsPassTheKhronosValidator
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/khronos_validator.sh $<TARGET_FILE:lightpack> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/gltf_validator)
set_tests_properties(GltfFixturesAndExportsPassTheKhronosValidator PROPERTIES LABELS gltf TIMEOUT 300)

# A glTF file made by another tool: meshoptimizer's gltfpack, quantized (KHR_mesh_quantization)
# as it writes by default, and not quantized.
add_test(NAME GltfFromGltfpackRendersLikeTheUnquantizedFile
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/gltfpack_file.sh $<TARGET_FILE:lightpack> ${GLTFPACK} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/gltfpack)
set_tests_properties(GltfFromGltfpackRendersLikeTheUnquantizedFile PROPERTIES LABELS gltf)
