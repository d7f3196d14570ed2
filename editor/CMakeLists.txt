# editor/model: the editor's logic (commands, undo/redo, connect validation, clipboard), with no
# window, so tests drive it directly. editor/viewer: the GLFW + ImGui window. editor/*.cpp: the
# fxplorer executable's subcommands (cmd_*.cpp) and main.
file(GLOB_RECURSE FX_EDITOR_MODEL_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp")
if(FX_EDITOR_MODEL_SOURCES)
  add_library(fx_editor_model STATIC ${FX_EDITOR_MODEL_SOURCES})
else()
  add_library(fx_editor_model INTERFACE)
endif()
target_include_directories(fx_editor_model INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
if(FX_EDITOR_MODEL_SOURCES)
  target_include_directories(fx_editor_model PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(fx_editor_model PUBLIC fx_engine PRIVATE fx_warnings nlohmann_json::nlohmann_json)
endif()

if(NOT FX_BUILD_APP)
  return()
endif()
file(GLOB FX_EDITOR_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
file(GLOB_RECURSE FX_VIEWER_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp")
add_executable(fxplorer ${FX_EDITOR_SOURCES} ${FX_VIEWER_SOURCES})
target_compile_definitions(fxplorer PRIVATE FX_VERSION="${PROJECT_VERSION}")
target_link_libraries(fxplorer PRIVATE fx_engine fx_editor_model fx_warnings CLI11::CLI11
                      nlohmann_json::nlohmann_json glfw PkgConfig::IMGUI PkgConfig::EPOXY)
