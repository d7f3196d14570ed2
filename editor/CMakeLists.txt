# SPDX-License-Identifier: MIT
# editor/model: the editor's logic (commands, undo/redo, connect validation, clipboard), with no
# window, so tests drive it directly. editor/viewer: the GLFW + ImGui window. editor/cli: the
# fxplorer executable's subcommands (cmd_*.cpp), what they share, and main.
file(GLOB_RECURSE FX_EDITOR_MODEL_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp")
if(FX_EDITOR_MODEL_SOURCES)
  add_library(fx_editor_model STATIC ${FX_EDITOR_MODEL_SOURCES})
else()
  add_library(fx_editor_model INTERFACE)
endif()
target_include_directories(fx_editor_model INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
if(FX_EDITOR_MODEL_SOURCES)
  target_include_directories(fx_editor_model PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(fx_editor_model PUBLIC fx_core PRIVATE fx_warnings nlohmann_json::nlohmann_json)
endif()

if(NOT FX_BUILD_APP)
  return()
endif()
# Two executables, split by what the commands link (docs/architecture.md, "Libraries and what
# they link"): fxplorer runs check, compile, nodes and tidy with fx_core and fx_glsl only, so it
# starts in milliseconds; it execs fxplorer-gl, next to it, for render, extract, view, mesh and video
# (gl_forward.cpp). fxplorer-gl is the whole CLI with GL, OpenImageIO, GLFW and the viewer.
# editor/cli/*.cpp build into fx_cli (the light commands and what they share) unless listed here.
set(FX_GL_COMMAND_SOURCES cmd_render.cpp cmd_extract.cpp cmd_mesh.cpp cmd_view.cpp cmd_video.cpp
                          frame_sequence.cpp progress_line.cpp cmd_thumbnails.cpp thumbnail_render.cpp
                          baked_bound.cpp)
list(TRANSFORM FX_GL_COMMAND_SOURCES PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/cli/")
file(GLOB FX_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
list(REMOVE_ITEM FX_CLI_SOURCES ${FX_GL_COMMAND_SOURCES} "${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/cli/gl_forward.cpp")
add_library(fx_cli STATIC ${FX_CLI_SOURCES})
target_include_directories(fx_cli PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/cli" "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(fx_cli PUBLIC FX_VERSION="${PROJECT_VERSION}")
set_source_files_properties(cli/main.cpp PROPERTIES COMPILE_DEFINITIONS "FX_RELEASE_DATE=\"${FX_RELEASE_DATE}\"")
target_link_libraries(fx_cli PUBLIC fx_core fx_glsl fx_editor_model CLI11::CLI11 nlohmann_json::nlohmann_json
                      PRIVATE fx_warnings)
# The page template of fxplorer export (editor/web/), embedded at build time as nodes/ are.
set(FX_WEB_TEMPLATE_CPP "${CMAKE_CURRENT_BINARY_DIR}/web_page_template.cpp")
add_custom_command(
  OUTPUT "${FX_WEB_TEMPLATE_CPP}"
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/web/page_template.html -DOUTPUT=${FX_WEB_TEMPLATE_CPP}
          -DFUNCTION=web_page_template -P ${PROJECT_SOURCE_DIR}/cmake/embed_file.cmake
  DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/web/page_template.html" "${PROJECT_SOURCE_DIR}/cmake/embed_file.cmake"
  COMMENT "Embedding the web page template (editor/web/page_template.html)")
target_sources(fx_cli PRIVATE "${FX_WEB_TEMPLATE_CPP}")

add_executable(fxplorer cli/main.cpp cli/gl_forward.cpp)
target_link_libraries(fxplorer PRIVATE fx_cli fx_warnings)
# Installed, fxplorer-gl is no command of its own: <prefix>/libexec/fxplorer/ (cmake/install.cmake),
# which fxplorer finds relative to itself, so the prefix can move.
file(RELATIVE_PATH FX_GL_DIR_FROM_BINDIR "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBEXECDIR}/fxplorer")
set_source_files_properties(cli/gl_forward.cpp PROPERTIES COMPILE_DEFINITIONS "FX_GL_DIR_FROM_BINDIR=\"${FX_GL_DIR_FROM_BINDIR}\"")

file(GLOB_RECURSE FX_VIEWER_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp")
# main.cpp alone differs between the two (FX_CLI_GL: no forwarding), so the other sources keep
# the flags and ccache entries they had.
add_library(fxplorer_gl_main OBJECT cli/main.cpp)
target_compile_definitions(fxplorer_gl_main PRIVATE FX_CLI_GL)
target_link_libraries(fxplorer_gl_main PRIVATE fx_cli fx_warnings)
add_executable(fxplorer-gl ${FX_GL_COMMAND_SOURCES} ${FX_VIEWER_SOURCES})
target_link_libraries(fxplorer-gl PRIVATE fxplorer_gl_main fx_cli fx_engine fx_editor_model fx_warnings glfw
                      PkgConfig::IMGUI PkgConfig::EPOXY)
add_dependencies(fxplorer fxplorer-gl)  # fxplorer is not whole without it

# The manual page and the bash completion, from the command line's own definitions (cli_docs.h),
# so they never drift from --help. Part of `all`: the install and the package take them from here.
set(FX_MAN_PAGE "${CMAKE_CURRENT_BINARY_DIR}/fxplorer.1")
set(FX_BASH_COMPLETION "${CMAKE_CURRENT_BINARY_DIR}/fxplorer.bash-completion")
add_custom_command(
  OUTPUT "${FX_MAN_PAGE}" "${FX_MAN_PAGE}.gz" "${FX_BASH_COMPLETION}"
  COMMAND fxplorer-gl --man-page > "${FX_MAN_PAGE}"
  COMMAND gzip -9 -n -c "${FX_MAN_PAGE}" > "${FX_MAN_PAGE}.gz"
  COMMAND fxplorer-gl --bash-completion > "${FX_BASH_COMPLETION}"
  DEPENDS fxplorer-gl
  COMMENT "Writing the manual page and the bash completion from fxplorer's command line")
add_custom_target(fxplorer_cli_docs ALL DEPENDS "${FX_MAN_PAGE}.gz" "${FX_BASH_COMPLETION}")
