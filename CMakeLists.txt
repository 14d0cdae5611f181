cmake_minimum_required(VERSION 3.25)
project(lightpack VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Real-time multi-light shading with OpenGL")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(LIGHTPACK_BUILD_GL "Build lightpack::gl and the lightpack tool (needs OpenGL headers)" ON)
option(LIGHTPACK_BUILD_TESTS "Build the test suite" ON)
option(LIGHTPACK_WERROR "Treat compiler warnings as errors" OFF)
option(LIGHTPACK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LIGHTPACK_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
option(LIGHTPACK_PYTHON "Build the Python module (apps/python; needs pybind11 and numpy, docs/python.md)" OFF)
option(LIGHTPACK_REQUIRE_TEST_TOOLS "Fail to configure when a tool some test needs is missing (scripts/test, CI)" OFF)

# Warnings apply to lightpack's own targets only (third-party headers are included as SYSTEM).
add_library(lightpack_warnings INTERFACE)
target_compile_options(lightpack_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion
                       # GCC 12 false positive on std::string concatenation at -O3 (GCC bug 105329)
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
                       # GCC 12 reports false "may be used uninitialized" inside libstdc++'s std::regex
                       # and std::function when instrumenting; the release preset keeps it on.
                       $<$<AND:$<BOOL:${LIGHTPACK_SANITIZE}>,$<CXX_COMPILER_ID:GNU>>:-Wno-maybe-uninitialized>
                       $<$<BOOL:${LIGHTPACK_WERROR}>:-Werror>)
if(LIGHTPACK_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(LIGHTPACK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# The web build: lightpack::core and lightpack::gl for WebAssembly + WebGL 2, and the pages
# (apps/web). Nothing else is built there (docs/web.md).
if(EMSCRIPTEN)
  include(cmake/web_dependencies.cmake)
  add_subdirectory(src)
  add_subdirectory(apps/web)
  return()
endif()

include(GNUInstallDirs)
find_package(glm REQUIRED)
find_package(fmt REQUIRED)

add_subdirectory(src)
add_subdirectory(bench)
if(LIGHTPACK_BUILD_GL)
  add_subdirectory(apps/lightpack)
  if(LIGHTPACK_PYTHON)
    add_subdirectory(apps/python)
  endif()
endif()

if(LIGHTPACK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LIGHTPACK_FUZZ)
  add_subdirectory(fuzz)
endif()

# Installation: headers, libraries, the GLSL include files and a CMake package.
include(CMakePackageConfigHelpers)
# One export set per component, so that find_package(lightpack COMPONENTS core) loads (and needs
# the libraries of) lightpack::core alone.
install(TARGETS lightpack_core EXPORT lightpackCoreTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT lightpackCoreTargets NAMESPACE lightpack:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lightpack)
if(LIGHTPACK_BUILD_GL)
  install(TARGETS lightpack_gl EXPORT lightpackGlTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT lightpackGlTargets NAMESPACE lightpack:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lightpack)
endif()
install(DIRECTORY include/lightpack DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY shaders/ DESTINATION ${CMAKE_INSTALL_DATADIR}/lightpack/shaders)
configure_package_config_file(cmake/lightpackConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/lightpackConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lightpack
                              PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/lightpackConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/lightpackConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/lightpackConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/lightpack)
