find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: no OpenGL. They build and run with LIGHTPACK_BUILD_GL=OFF.
add_executable(lightpack_unit_tests
  unit/attenuation_test.cpp
  unit/spotlight_test.cpp
  unit/shading_test.cpp
  unit/validation_test.cpp
  unit/packing_test.cpp
  unit/light_manager_test.cpp
)
target_link_libraries(lightpack_unit_tests PRIVATE lightpack::core GTest::gtest_main lightpack_warnings)
gtest_discover_tests(lightpack_unit_tests DISCOVERY_MODE PRE_TEST)
