if(NOT EMSCRIPTEN)  # the web build makes these targets in cmake/web_dependencies.cmake
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
  find_package(tinyexr REQUIRED)
  find_package(nlohmann_json REQUIRED)
  find_package(tinyobjloader REQUIRED)
  find_package(TinyGLTF REQUIRED)
  # JPEG and WebP output (thumbnails): libjpeg-turbo's TurboJPEG and libwebp.
  pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET GLOBAL libturbojpeg)  # GLOBAL: the tests decode with them
  pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET GLOBAL libwebp)
  set(LIGHTPACK_IMAGE_ENCODERS PkgConfig::TURBOJPEG PkgConfig::WEBP)
  # Compressed glTF meshes (EXT_meshopt_compression, KHR_draco_mesh_compression); not in the web build.
  # Draco from its static archive: Debian's libdraco.so also exports a tinygltf and an stb_image
  # of its own, whose symbols would stand in for libtinygltf's and libstb's in the process (every
  # glTF load then crashes). From the archive only what is still undefined is linked, so it must
  # come after stb and tinygltf on the link line (below), or it brings its copies of both.
  find_package(meshoptimizer REQUIRED)
  find_library(LIGHTPACK_DRACO_ARCHIVE NAMES libdraco.a REQUIRED)
  set(LIGHTPACK_MESH_DECODERS meshoptimizer::meshoptimizer ${LIGHTPACK_DRACO_ARCHIVE})
endif()
find_package(Threads REQUIRED)  # the texture decoders' threads (base/parallel.cpp)

# lightpack::core — lights, packing, the CPU reference, scenes. No OpenGL in here.
add_library(lightpack_core STATIC
  base/file_io.cpp
  base/log.cpp
  base/slot_pool.cpp
  base/spelling.cpp
  base/timings.cpp
  base/parallel.cpp
  assets/image_io.cpp
  assets/image_encoders.cpp
  assets/mesh.cpp
  assets/tangents.cpp
  assets/texture.cpp
  assets/mip_levels.cpp
  assets/panorama.cpp
  lights/light.cpp
  lights/light_design.cpp
  lights/packing.cpp
  lights/shading.cpp
  lights/material.cpp
  lights/pbr.cpp
  lights/ibl.cpp
  lights/ggx_lut_table.cpp
  lights/tone_mapping.cpp
  lights/light_table.cpp
  lights/light_manager.cpp
  scene/scene.cpp
  scene/normal_map_tangents.cpp
  scene/orbit.cpp
  scene/scene_reader.cpp
  scene/scene_writer.cpp
  scene/scene_material_json.cpp
  scene/json_fields.cpp
  scene/json_patch.cpp
  gltf/gltf_import.cpp
  gltf/gltf_model.cpp
  gltf/gltf_accessors.cpp
  gltf/gltf_export.cpp
  gltf/gltf_variants.cpp
  gltf/gltf_kept_extensions.cpp
  gltf/gltf_compression.cpp
  loading/scene_assets.cpp
  clustering/frame_view.cpp
  clustering/clustering.cpp
  shadows/shadows.cpp
)
add_library(lightpack::core ALIAS lightpack_core)
target_compile_definitions(lightpack_core PRIVATE LIGHTPACK_VERSION="${PROJECT_VERSION}"
                           $<$<NOT:$<BOOL:${EMSCRIPTEN}>>:LIGHTPACK_HAS_EXR=1 LIGHTPACK_HAS_JPEG_WEBP=1 LIGHTPACK_HAS_MESH_DECODERS=1>)
set_target_properties(lightpack_core PROPERTIES EXPORT_NAME core OUTPUT_NAME lightpack_core
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(lightpack_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # src/: private headers by their folder ("scene/problem_list.hpp")
# The public headers are C++20 (std::span, defaulted comparisons): a consumer that links the
# library gets the requirement with it (tests/tools/readme_example.sh builds the README's
# program with only the README's two CMake lines).
target_compile_features(lightpack_core PUBLIC cxx_std_20)
target_link_libraries(lightpack_core PUBLIC glm::glm
                      PRIVATE fmt::fmt PkgConfig::STB ${LIGHTPACK_IMAGE_ENCODERS} tinyexr::tinyexr Threads::Threads $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
                              tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF
                              ${LIGHTPACK_MESH_DECODERS} $<BUILD_INTERFACE:lightpack_warnings>)  # after TinyGLTF: see above

if(NOT LIGHTPACK_BUILD_GL)
  return()
endif()

# lightpack::gl — contexts, RAII objects, Program, the renderers. Shaders are embedded.
if(NOT EMSCRIPTEN)
  pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
  find_package(glfw3 REQUIRED)
endif()

file(GLOB_RECURSE LIGHTPACK_SHADER_FILES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/shaders/*.glsl ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}/shaders -DOUTPUT=${embedded}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${LIGHTPACK_SHADER_FILES} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding GLSL from shaders/")

if(EMSCRIPTEN)
  set(LIGHTPACK_CONTEXTS gl/context_web.cpp)  # a WebGL 2 context on a canvas
else()
  set(LIGHTPACK_CONTEXTS gl/context_egl.cpp gl/context_glfw.cpp)
endif()
add_library(lightpack_gl STATIC
  gl/context_common.cpp
  ${LIGHTPACK_CONTEXTS}
  gl/objects.cpp
  gl/shader_library.cpp
  gl/program.cpp
  gl/uniform_array_lights.cpp
  gl/light_uniforms.cpp
  gl/scene_geometry.cpp
  gl/shadow_maps.cpp
  gl/renderer.cpp
  gl/presenter.cpp
  gl/multisample.cpp
  gl/environment_maps.cpp
  gl/scene_view.cpp
  gl/forward_renderer.cpp
  gl/texel_table_lights.cpp
  gl/clustered_lights.cpp
  gl/clustered_renderer.cpp
  ${embedded}
)
add_library(lightpack::gl ALIAS lightpack_gl)
set_target_properties(lightpack_gl PROPERTIES EXPORT_NAME gl OUTPUT_NAME lightpack_gl
                      POSITION_INDEPENDENT_CODE ON)
if(EMSCRIPTEN)
  target_link_libraries(lightpack_gl PUBLIC lightpack_core PRIVATE fmt::fmt lightpack_warnings)
else()
  target_link_libraries(lightpack_gl PUBLIC lightpack_core PkgConfig::EPOXY
                        PRIVATE glfw fmt::fmt $<BUILD_INTERFACE:lightpack_warnings>)
endif()
