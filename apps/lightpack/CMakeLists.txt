find_package(CLI11 REQUIRED)
add_executable(lightpack
  main.cpp
  cli.cpp
  render_command.cpp
  validate_command.cpp
  info_command.cpp
  bench_command.cpp
)
target_link_libraries(lightpack PRIVATE lightpack::gl CLI11::CLI11 fmt::fmt lightpack_warnings)
install(TARGETS lightpack RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
