# The web build (emscripten): the same targets the desktop build finds with find_package, made
# from Debian's header-only packages in /usr/include. -idirafter puts /usr/include after
# emscripten's own sysroot, so that only the headers emscripten lacks (glm, fmt, nlohmann, stb,
# tinygltf, tinyobjloader) come from there, never glibc's. The libraries Debian ships compiled
# (stb, tinygltf, tinyobjloader) are compiled for WebAssembly by apps/web/third_party.cpp; fmt is
# header-only here. tinyexr needs zlib, which emscripten would download: the web build has no EXR.
set(LIGHTPACK_HOST_INCLUDE /usr/include)
function(lightpack_host_headers target)
  add_library(${target} INTERFACE IMPORTED GLOBAL)
  set_target_properties(${target} PROPERTIES INTERFACE_COMPILE_OPTIONS "-idirafter${LIGHTPACK_HOST_INCLUDE};${ARGN}")
endfunction()
lightpack_host_headers(glm::glm)
lightpack_host_headers(fmt::fmt)
set_property(TARGET fmt::fmt PROPERTY INTERFACE_COMPILE_DEFINITIONS FMT_HEADER_ONLY=1)
lightpack_host_headers(nlohmann_json::nlohmann_json)
lightpack_host_headers(tinyobjloader::tinyobjloader)
lightpack_host_headers(TinyGLTF::TinyGLTF "-idirafter${LIGHTPACK_HOST_INCLUDE}/stb")
lightpack_host_headers(PkgConfig::STB "-idirafter${LIGHTPACK_HOST_INCLUDE}/stb")
add_library(tinyexr::tinyexr INTERFACE IMPORTED GLOBAL)  # absent: image_io.cpp writes no EXR here

# lightpack reports bad input by throwing lightpack::Error: C++ exceptions on, everywhere.
add_compile_options(-fexceptions)
add_link_options(-fexceptions)
