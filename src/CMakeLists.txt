# lightpack::core — lights, packing, the CPU reference, scenes. No OpenGL in here.
add_library(lightpack_core STATIC
  light.cpp
  packing.cpp
  shading.cpp
  light_manager.cpp
)
add_library(lightpack::core ALIAS lightpack_core)
set_target_properties(lightpack_core PROPERTIES EXPORT_NAME core OUTPUT_NAME lightpack_core
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(lightpack_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(lightpack_core PUBLIC glm::glm PRIVATE fmt::fmt $<BUILD_INTERFACE:lightpack_warnings>)
