find_package(GTest REQUIRED)
find_package(nlohmann_json REQUIRED)
include(GoogleTest)
# tests/support: the helpers every test folder shares (test_support.hpp).
include_directories(${CMAKE_CURRENT_SOURCE_DIR}/support)

# A test that needs a tool beyond the build (gltfpack, glslangValidator, Xvfb, Node.js and
# npm, universal-ctags) is registered only where the tool is found; configuring says what is
# skipped. With LIGHTPACK_REQUIRE_TEST_TOOLS (scripts/test, CI) a missing tool is an error, so
# there every test runs.
function(lightpack_find_test_tool var program purpose)
  find_program(${var} ${program})
  if(NOT ${var})
    if(LIGHTPACK_REQUIRE_TEST_TOOLS)
      message(FATAL_ERROR "${program} not found; it is needed for ${purpose} (scripts/install-deps installs it)")
    endif()
    message(STATUS "lightpack: ${program} not found; skipping ${purpose}")
  endif()
endfunction()

# Unit tests: no OpenGL. They build and run with LIGHTPACK_BUILD_GL=OFF.
add_executable(lightpack_unit_tests
  unit/attenuation_test.cpp
  unit/spotlight_test.cpp
  unit/light_design_test.cpp
  unit/parallel_test.cpp
  unit/shading_test.cpp
  unit/pbr_test.cpp
  unit/ibl_test.cpp
  unit/validation_test.cpp
  unit/packing_test.cpp
  unit/light_manager_test.cpp
  unit/light_table_test.cpp
  unit/enum_names_test.cpp
  unit/orbit_test.cpp
  unit/bad_scene_test.cpp
  unit/scene_edit_test.cpp
  unit/scene_io_test.cpp
  unit/assets_test.cpp
  unit/clustering_test.cpp
  unit/frame_view_test.cpp
  unit/gltf_test.cpp
  unit/fuzz_regression_test.cpp
  unit/shadows_test.cpp
  unit/tangents_test.cpp
  unit/gltf_compression_test.cpp
  ${PROJECT_SOURCE_DIR}/fuzz/targets.cpp
)
target_compile_definitions(lightpack_unit_tests PRIVATE LIGHTPACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
lightpack_find_test_tool(GLTFPACK gltfpack "the tests of files written by meshoptimizer's gltfpack")
if(GLTFPACK)
  target_compile_definitions(lightpack_unit_tests PRIVATE GLTFPACK="${GLTFPACK}")
endif()
target_include_directories(lightpack_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
# (The Draco tests encode with the archive lightpack::core links, after stb and tinygltf: linked
# again here, before them, it would bring its own copies of both; src/CMakeLists.txt says why.)
target_link_libraries(lightpack_unit_tests PRIVATE lightpack::core lightpack_bench_scene GTest::gtest_main lightpack_warnings)
gtest_discover_tests(lightpack_unit_tests DISCOVERY_MODE PRE_TEST)
add_test(NAME CoreHasNoOpenGLDependency
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/core_has_no_gl.cmake)

# The structure rules (docs/architecture.md): layers, function lengths, design references; and a
# self-test that the checker finds each kind of violation.
find_package(Python3 COMPONENTS Interpreter)
lightpack_find_test_tool(CTAGS ctags "scripts/check-structure (universal-ctags finds long functions)")
if(Python3_FOUND AND CTAGS)
  add_test(NAME StructureChecksPass COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-structure)
  add_test(NAME StructureChecksFindEachViolation
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_structure_selftest.sh ${PROJECT_SOURCE_DIR}/scripts/check-structure
                   ${CMAKE_CURRENT_BINARY_DIR}/check_structure_selftest)
endif()

# The API reference (docs/api/Doxyfile): Doxygen over the public headers, every warning an error.
lightpack_find_test_tool(DOXYGEN doxygen "the API reference's build (scripts/build-api-docs)")
if(DOXYGEN)
  add_test(NAME ApiReferenceBuildsWithoutWarnings COMMAND ${PROJECT_SOURCE_DIR}/scripts/build-api-docs)
endif()

if(NOT LIGHTPACK_BUILD_GL)
  return()
endif()

# GL tests: a real headless EGL context (llvmpipe here), never skipped.
add_executable(lightpack_gl_tests
  gl/gl_test.cpp
  gl/program_gl_test.cpp
  gl/parity_gl_test.cpp
  gl/present_gl_test.cpp
  gl/objects_gl_test.cpp
  gl/clustered_gl_test.cpp
  gl/environment_gl_test.cpp
  gl/clustered_lights_gl_test.cpp
  gl/tiles_gl_test.cpp
  gl/gltf_gl_test.cpp
  gl/gltf_corpus_gl_test.cpp
  gl/soak_gl_test.cpp
  gl/shadows_gl_test.cpp
)
target_compile_definitions(lightpack_gl_tests PRIVATE LIGHTPACK_TEST_SHADER_DIR="${CMAKE_CURRENT_SOURCE_DIR}/gl/shaders"
                           LIGHTPACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(lightpack_gl_tests PRIVATE lightpack::gl lightpack_bench_scene GTest::gtest_main lightpack_warnings)
gtest_discover_tests(lightpack_gl_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS gl)

# Contexts made and destroyed around GL objects: no shared context, one process per case.
add_executable(lightpack_gl_lifetime_tests gl/lifetime_gl_test.cpp)
target_link_libraries(lightpack_gl_lifetime_tests PRIVATE lightpack::gl GTest::gtest_main lightpack_warnings)
gtest_discover_tests(lightpack_gl_lifetime_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS gl)

# Writes src/lights/ggx_lut_table.cpp (the split-sum table the renderers ship):
# build/release/tests/make_ggx_lut src/lights/ggx_lut_table.cpp
add_executable(make_ggx_lut tools/make_ggx_lut.cpp)
target_link_libraries(make_ggx_lut PRIVATE lightpack::core lightpack_warnings)

# Every shipped shader, assembled as Program assembles it, passes the reference compiler.
lightpack_find_test_tool(GLSLANG_VALIDATOR glslangValidator "checking the shipped shaders with the reference compiler")
if(GLSLANG_VALIDATOR)
  add_executable(dump_shaders tools/dump_shaders.cpp)
  target_link_libraries(dump_shaders PRIVATE lightpack::gl lightpack_warnings)
  target_include_directories(dump_shaders PRIVATE ${PROJECT_SOURCE_DIR})  # src/gl/shadow_maps.hpp: the shadow defines
  add_test(NAME ShippedShadersPassGlslangValidator
           COMMAND ${CMAKE_COMMAND} -DDUMP=$<TARGET_FILE:dump_shaders> -DVALIDATOR=${GLSLANG_VALIDATOR}
                   -DDIR=${CMAKE_CURRENT_BINARY_DIR}/assembled_shaders -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/validate_shaders.cmake)
endif()

# Another project builds against the installed package and draws with lightpack's GLSL.
add_test(NAME InstalledPackageExampleBuildsAndRenders
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/embed_example.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/embed_example)
# Label "package": an instrumented (sanitizer) install cannot be linked by a plain consumer.
set_tests_properties(InstalledPackageExampleBuildsAndRenders PROPERTIES LABELS "gl;package" TIMEOUT 300)
# The README's program, extracted from README.md, built against the installed package and run.
add_test(NAME ReadmeExampleBuildsAndRenders
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/readme_example.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/readme_example)
set_tests_properties(ReadmeExampleBuildsAndRenders PROPERTIES LABELS "gl;package" TIMEOUT 300)
# examples/embed-many-lights against the installed package: its picture = lightpack render's.
add_test(NAME ManyLightsExampleMatchesTheClusteredRenderer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/many_lights_example.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/many_lights_example $<TARGET_FILE:lightpack>)
set_tests_properties(ManyLightsExampleMatchesTheClusteredRenderer PROPERTIES LABELS "gl;package" TIMEOUT 300)
# find_package(lightpack COMPONENTS core) with libepoxy and GLFW hidden: core works, gl says why not.
add_test(NAME CorePackageNeedsNoOpenGLLibraries
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/package_components.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/package_components)
set_tests_properties(CorePackageNeedsNoOpenGLLibraries PROPERTIES LABELS package TIMEOUT 300)

# The command line as users run it: bad input, usage errors, goldens, the float reference check.
add_library(run_lightpack STATIC cli/run_lightpack.cpp)
target_compile_definitions(run_lightpack PUBLIC
  LIGHTPACK_EXE="$<TARGET_FILE:lightpack>" LIGHTPACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LIGHTPACK_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
target_link_libraries(run_lightpack PRIVATE lightpack_warnings)
add_dependencies(run_lightpack lightpack)

add_executable(lightpack_cli_tests cli/cli_test.cpp cli/anti_aliasing_test.cpp cli/environment_test.cpp
               cli/assignment_test.cpp cli/render_views_test.cpp cli/thumbnails_test.cpp)
find_package(tinyexr REQUIRED)
target_link_libraries(lightpack_cli_tests PRIVATE run_lightpack lightpack::core tinyexr::tinyexr nlohmann_json::nlohmann_json GTest::gtest_main
                      PkgConfig::TURBOJPEG PkgConfig::WEBP
                      lightpack_warnings)
gtest_discover_tests(lightpack_cli_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS cli)

# A 16384² render in tiles: release builds only (label "large"; 7 GB, most of a minute).
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
add_executable(lightpack_large_tests cli/large_image_test.cpp)
target_link_libraries(lightpack_large_tests PRIVATE run_lightpack PkgConfig::STB GTest::gtest_main lightpack_warnings)
gtest_discover_tests(lightpack_large_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS large TIMEOUT 600)

# The windowed tools under Xvfb, each run on a server of its own (tests/tools/with_xvfb.sh says
# why not xvfb-run); one at a time, so that two windowed runs never share the 2 cores.
lightpack_find_test_tool(XVFB Xvfb "the windowed tools' tests (they run under Xvfb)")
if(XVFB)
  set(XVFB_RUN "${CMAKE_CURRENT_SOURCE_DIR}/tools/with_xvfb.sh ${XVFB}")
  add_executable(lightpack_tool_tests cli/tool_test.cpp)
  target_compile_definitions(lightpack_tool_tests PRIVATE XVFB_RUN="${XVFB_RUN}")
  target_link_libraries(lightpack_tool_tests PRIVATE run_lightpack lightpack::core nlohmann_json::nlohmann_json
                        GTest::gtest_main lightpack_warnings)
  gtest_discover_tests(lightpack_tool_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS tools RESOURCE_LOCK xvfb)
  # Idle windows sleep: each tool left alone uses under 5 % of a core.
  add_test(NAME IdleWindowsUseUnderFivePercentOfACore
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/idle_cpu.sh $<TARGET_FILE:lightpack> ${XVFB} ${PROJECT_SOURCE_DIR})
  set_tests_properties(IdleWindowsUseUnderFivePercentOfACore PROPERTIES LABELS tools RESOURCE_LOCK xvfb TIMEOUT 120)
  # docs/tutorial/ true to the code (scripts/tutorial): quotes, pictures, links, explorer settings,
  # the chapters' order; and a self-test that it finds each kind of problem. Its pictures' pixels
  # are the golden test's (Golden.TutorialPicturesMatch).
  if(Python3_FOUND)
    add_test(NAME TutorialIsCurrent COMMAND ${PROJECT_SOURCE_DIR}/scripts/tutorial check $<TARGET_FILE:lightpack>
                                            --xvfb ${CMAKE_CURRENT_SOURCE_DIR}/tools/with_xvfb.sh ${XVFB})
    add_test(NAME TutorialCheckFindsEachProblem
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/tutorial_selftest.sh ${PROJECT_SOURCE_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/tutorial_selftest $<TARGET_FILE:lightpack>
                     ${CMAKE_CURRENT_SOURCE_DIR}/tools/with_xvfb.sh ${XVFB})
    set_tests_properties(TutorialIsCurrent TutorialCheckFindsEachProblem PROPERTIES LABELS tools TIMEOUT 300)
  endif()
endif()

# The Khronos glTF validator (from the npm registry, pinned in tests/gltf/validator) on the
# fixtures and on lightpack's own exports: 0 errors.
lightpack_find_test_tool(NPM npm "the Khronos glTF validator's test (from the npm registry)")
lightpack_find_test_tool(NODE node "the Khronos glTF validator's test (it runs on Node.js)")
if(NPM AND NODE)
  add_test(NAME GltfFixturesAndExportsPassTheKhronosValidator
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/khronos_validator.sh $<TARGET_FILE:lightpack> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/gltf_validator)
  set_tests_properties(GltfFixturesAndExportsPassTheKhronosValidator PROPERTIES LABELS gltf TIMEOUT 300)
endif()

# The web pages (scripts/build-web: WebAssembly + WebGL 2) in headless chromium, against the
# desktop's CPU reference and renders (tests/web/pages.test.mjs, docs/web.md#tests).
lightpack_find_test_tool(EMCC emcc "the web pages' browser tests (Debian's emscripten builds them)")
lightpack_find_test_tool(CHROMIUM chromium "the web pages' browser tests (Debian's chromium runs them)")
if(EMCC AND CHROMIUM AND NPM AND NODE AND XVFB)
  add_test(NAME WebPagesPassTheBrowserTests
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/web_pages.sh $<TARGET_FILE:lightpack> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/web_pages ${XVFB} ${CHROMIUM})
  set_tests_properties(WebPagesPassTheBrowserTests PROPERTIES LABELS web RESOURCE_LOCK xvfb TIMEOUT 1800)
endif()

# A glTF file made by another tool: meshoptimizer's gltfpack, quantized (KHR_mesh_quantization)
# as it writes by default, and not quantized.
if(GLTFPACK)
  add_test(NAME GltfFromGltfpackRendersLikeTheUnquantizedFile
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/gltfpack_file.sh $<TARGET_FILE:lightpack> ${GLTFPACK} ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/gltfpack)
  set_tests_properties(GltfFromGltfpackRendersLikeTheUnquantizedFile PROPERTIES LABELS gltf)
endif()

# The Python module (apps/python, docs/python.md) with Debian's pytest: one test per file of
# tests/python. No bytecode or pytest cache is written into the source tree.
if(LIGHTPACK_PYTHON)
  foreach(name light_model scene render stubs dask readme curves)
    add_test(NAME Python.${name}
             COMMAND ${LIGHTPACK_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${name}.py)
    set_tests_properties(Python.${name} PROPERTIES LABELS "python;gl" TIMEOUT 600
                         ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;LIGHTPACK_EXE=$<TARGET_FILE:lightpack>;LIGHTPACK_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
