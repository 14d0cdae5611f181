# libFuzzer targets (clang: cmake --preset fuzz). The target bodies (targets.cpp) are also built
# into the normal test suite, which replays the corpus and every kept regression input.
foreach(target scene_json obj gltf texture lights panorama)
  set(function ${target})
  if(target STREQUAL "scene_json")
    set(function sceneJson)
  endif()
  add_executable(fuzz_${target} fuzz_main.cpp targets.cpp)
  target_compile_definitions(fuzz_${target} PRIVATE LIGHTPACK_FUZZ_TARGET=${function})
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${target} PRIVATE lightpack::core fmt::fmt)
endforeach()
