find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# How render, view and the Python module show a scene beyond what its file says (the default
# rig, the environment light and its cache, the timed first frame): no window, no ImGui, and
# position-independent, since the Python module is a shared library.
add_library(lightpack_show STATIC
  ui/show_options.cpp
  ui/environment_light.cpp
  ui/timed_frame.cpp
)
target_include_directories(lightpack_show PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightpack_show PUBLIC lightpack::gl CLI11::CLI11 PRIVATE fmt::fmt lightpack_warnings)
set_target_properties(lightpack_show PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The windowed tools' shared layer: a GLFW window with Dear ImGui, scripting options, 3D view.
add_library(lightpack_ui STATIC
  ui/tool_window.cpp
  ui/script_options.cpp
  ui/panels.cpp
  ui/plot.cpp
  ui/settings.cpp
  explore/attenuation_model.cpp
  explore/spotlight_model.cpp
  ui/legend.cpp
  ui/image_text.cpp
  ui/shadow_sheet.cpp
  ui/timings_table.cpp
  explore/attenuation_explorer.cpp
  explore/spotlight_explorer.cpp
  explore/explorer_frame.cpp
  view/viewer.cpp
  view/viewer_panels.cpp
)
target_include_directories(lightpack_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lightpack_ui PUBLIC lightpack_show lightpack::gl CLI11::CLI11 PkgConfig::IMGUI glfw
                      PRIVATE fmt::fmt PkgConfig::STB lightpack_warnings)

add_executable(lightpack
  main.cpp
  cli.cpp
  render_command.cpp
  render_batch.cpp
  render_views.cpp
  render_manifest.cpp
  validate_command.cpp
  info_command.cpp
  bench_command.cpp
  bench_load.cpp
  explore_command.cpp
  view_command.cpp
  convert_command.cpp
  assignment_command.cpp
  assignment/checks.cpp
  assignment/surfaces.cpp
)
find_package(nlohmann_json REQUIRED)
target_link_libraries(lightpack PRIVATE lightpack_ui lightpack::gl lightpack_bench_scene CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json lightpack_warnings)
# --version says the project's version (CMakeLists.txt's project()), not a literal of its own.
target_compile_definitions(lightpack PRIVATE LIGHTPACK_VERSION="${PROJECT_VERSION}")
install(TARGETS lightpack RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
