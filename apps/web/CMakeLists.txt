# The web pages' module (docs/web.md): lightpack::core and lightpack::gl in WebAssembly, the
# explorers' models from apps/lightpack (no ImGui in them) and a small embind API, written as
# lightpack.js + lightpack.wasm. scripts/build-web copies them beside the pages in web/.
add_executable(lightpack_web
  web_api.cpp
  stage.cpp
  third_party.cpp
  ${PROJECT_SOURCE_DIR}/apps/lightpack/ui/settings.cpp
  ${PROJECT_SOURCE_DIR}/apps/lightpack/ui/environment_light.cpp
  ${PROJECT_SOURCE_DIR}/apps/lightpack/explore/attenuation_model.cpp
  ${PROJECT_SOURCE_DIR}/apps/lightpack/explore/spotlight_model.cpp)
target_include_directories(lightpack_web PRIVATE ${PROJECT_SOURCE_DIR}/apps/lightpack)
target_link_libraries(lightpack_web PRIVATE lightpack::gl fmt::fmt nlohmann_json::nlohmann_json PkgConfig::STB
                      TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader lightpack_warnings)
set_target_properties(lightpack_web PROPERTIES OUTPUT_NAME lightpack SUFFIX .js)
# A module factory (createLightpack), WebGL 2 only, a heap that grows with the scene, the
# in-memory file system for scenes the user drops, exceptions caught in C++ (messages, not aborts).
target_link_options(lightpack_web PRIVATE --bind -fexceptions -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
                    -sALLOW_MEMORY_GROWTH=1 -sMODULARIZE=1 -sEXPORT_NAME=createLightpack
                    -sEXPORTED_RUNTIME_METHODS=FS -sENVIRONMENT=web)
