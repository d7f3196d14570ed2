# The fxplorer executable: subcommands (cmd_*.cpp) over fx_engine.
file(GLOB FX_EDITOR_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(fxplorer ${FX_EDITOR_SOURCES})
target_compile_definitions(fxplorer PRIVATE FX_VERSION="${PROJECT_VERSION}")
target_link_libraries(fxplorer PRIVATE fx_engine fx_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
