# fx_engine: everything but the window. Public headers in include/fx, sources in src/.
find_package(TinyGLTF REQUIRED)  # Debian's shared libtinygltf, for mesh export (src/mesh)
file(GLOB_RECURSE FX_ENGINE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(fx_engine STATIC ${FX_ENGINE_SOURCES})
target_include_directories(fx_engine PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include"
                                     PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(fx_engine
  PUBLIC fx_nodes glm::glm
  PUBLIC nlohmann_json::nlohmann_json  # fx/json_reader.h
  PRIVATE fx_warnings
          glslang::glslang glslang::glslang-default-resource-limits
          PkgConfig::EPOXY PkgConfig::EGL PkgConfig::OIIO Threads::Threads TinyGLTF::TinyGLTF)
