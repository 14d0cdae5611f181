# The Python module `lightpack` (docs/python.md): the compiled part `lightpack._lightpack` and the
# package around it, assembled in ${PROJECT_BINARY_DIR}/python (the tests' PYTHONPATH) and
# installed into the prefix's Python path.

# Debian's python3 is the one its python3-* packages (numpy, pytest, dask) are installed for; a
# python3 earlier in PATH (pyenv, a virtual environment) may lack them.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)
# The tests run the package with this interpreter (tests/CMakeLists.txt).
set(LIGHTPACK_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "the Python the module is built for")

set(LIGHTPACK_PYTHON_PACKAGE ${PROJECT_BINARY_DIR}/python/lightpack)
pybind11_add_module(lightpack_python MODULE
  module.cpp
  light_bindings.cpp
  reference_bindings.cpp
  material_bindings.cpp
  collection_bindings.cpp
  scene_bindings.cpp
  render_bindings.cpp
)
set_target_properties(lightpack_python PROPERTIES OUTPUT_NAME _lightpack
                      LIBRARY_OUTPUT_DIRECTORY ${LIGHTPACK_PYTHON_PACKAGE})
target_link_libraries(lightpack_python PRIVATE lightpack_show lightpack::gl fmt::fmt lightpack_warnings)
target_compile_definitions(lightpack_python PRIVATE LIGHTPACK_VERSION="${PROJECT_VERSION}")

# The package's Python files beside the module, copied whenever one changes (the tests import
# the package from the build).
set(package_files __init__.py _lightpack.pyi py.typed)
set(copied)
foreach(file IN LISTS package_files)
  add_custom_command(OUTPUT ${LIGHTPACK_PYTHON_PACKAGE}/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/lightpack/${file} ${LIGHTPACK_PYTHON_PACKAGE}/${file}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lightpack/${file})
  list(APPEND copied ${LIGHTPACK_PYTHON_PACKAGE}/${file})
endforeach()
add_custom_target(lightpack_python_package ALL DEPENDS ${copied})

# Where Debian's python3 looks under a prefix: /usr/local/lib/python3.11/dist-packages for the
# default prefix /usr/local (docs/python.md#installing).
set(LIGHTPACK_PYTHON_INSTALL_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages
    CACHE STRING "Where cmake --install puts the Python package, relative to the prefix")
install(TARGETS lightpack_python LIBRARY DESTINATION ${LIGHTPACK_PYTHON_INSTALL_DIR}/lightpack)
list(TRANSFORM package_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/lightpack/)
install(FILES ${package_files} DESTINATION ${LIGHTPACK_PYTHON_INSTALL_DIR}/lightpack)
