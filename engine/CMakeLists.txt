# SPDX-License-Identifier: MIT
# The engine, one static library per dependency (docs/architecture.md, "Libraries and what they
# link"): a library's sources are the .cpp files under its folder src/<lib>/, so a new file lands
# in the library of the folder it is put in. Public headers for all of them are in include/fx.
#   fx_core   src/core   graph model, graph files, JSON reader, node library, code generator: JSON + GLM only
#   fx_glsl   src/glsl   glslang validation of generated shaders
#   fx_gl     src/gl     EGL headless context, GL programs, the renderer and render jobs
#   fx_image  src/image  image files (OpenImageIO)
#   fx_mesh   src/mesh   isosurface extraction (samples the field on the GPU) and glTF export (tinygltf)
# fx_engine aggregates them for the viewer, the tests and the benchmarks.
find_package(TinyGLTF REQUIRED)  # Debian's shared libtinygltf, for mesh export (src/mesh)

function(fx_engine_sources out)
  set(sources)
  foreach(folder IN LISTS ARGN)
    file(GLOB_RECURSE found CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/${folder}/*.cpp")
    list(APPEND sources ${found})
  endforeach()
  set(${out} ${sources} PARENT_SCOPE)
endfunction()

fx_engine_sources(FX_CORE_SOURCES core)
add_library(fx_core STATIC ${FX_CORE_SOURCES})
target_include_directories(fx_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include"
                                   PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src/core")
target_link_libraries(fx_core
  PUBLIC fx_nodes glm::glm
  PUBLIC nlohmann_json::nlohmann_json  # fx/json_reader.h
  PRIVATE fx_warnings)

fx_engine_sources(FX_GLSL_SOURCES glsl)
add_library(fx_glsl STATIC ${FX_GLSL_SOURCES})
target_link_libraries(fx_glsl PUBLIC fx_core
                      PRIVATE fx_warnings glslang::glslang glslang::glslang-default-resource-limits)

# gl/ and mesh/ include each other's private headers as "gl/..."; hence src/ on their path.
fx_engine_sources(FX_GL_SOURCES gl)
add_library(fx_gl STATIC ${FX_GL_SOURCES})
target_include_directories(fx_gl PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(fx_gl PUBLIC fx_core
                      PRIVATE fx_warnings fx_glsl PkgConfig::EPOXY PkgConfig::EGL Threads::Threads)

fx_engine_sources(FX_IMAGE_SOURCES image)
add_library(fx_image STATIC ${FX_IMAGE_SOURCES})
target_link_libraries(fx_image PUBLIC fx_core PRIVATE fx_warnings PkgConfig::OIIO)

fx_engine_sources(FX_MESH_SOURCES mesh)
add_library(fx_mesh STATIC ${FX_MESH_SOURCES})
target_include_directories(fx_mesh PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(fx_mesh PUBLIC fx_core
                      PRIVATE fx_warnings fx_gl PkgConfig::EPOXY TinyGLTF::TinyGLTF)

add_library(fx_engine INTERFACE)
target_link_libraries(fx_engine INTERFACE fx_core fx_glsl fx_gl fx_image fx_mesh)
