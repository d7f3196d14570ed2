# SPDX-License-Identifier: MIT
# GoogleTest executables, one per set of libraries; every TEST becomes a CTest test
# (gtest_discover_tests). tests/core/*.cpp: fx_core_tests, linked with fx_core alone (the graph
# model, graph files, node library and code generator build without GL, glslang or OpenImageIO).
# tests/*.cpp: fx_tests, the rest (renderer, viewer, CLI).
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB FX_CORE_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp")
add_executable(fx_core_tests ${FX_CORE_TEST_SOURCES})
target_include_directories(fx_core_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(fx_core_tests PRIVATE fx_core fx_warnings GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(fx_core_tests PRIVATE
  FX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(fx_core_tests WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 LABELS unit)

file(GLOB FX_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
# The fuzz harnesses' checks (tests/fuzz), to replay their regression inputs in every build.
add_executable(fx_tests ${FX_TEST_SOURCES} fuzz/fuzz_checks.cpp)
# engine/src: the no-GL parts of the renderer unit-tested on their own (gl/draw_scheduler.h).
target_include_directories(fx_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/fuzz" "${PROJECT_SOURCE_DIR}/engine/src")
target_link_libraries(fx_tests PRIVATE fx_engine fx_editor_model fx_warnings GTest::gtest_main
                      nlohmann_json::nlohmann_json PkgConfig::OIIO)
target_compile_definitions(fx_tests PRIVATE
  FX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FX_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  FX_BINARY="$<TARGET_FILE:fxplorer>"
  FX_VERSION_FOR_TESTS="${PROJECT_VERSION}")
add_dependencies(fx_tests fxplorer fxplorer-gl)
# The record of shaders glslang accepted (engine/src/glsl/validation_cache.h) goes to the build
# folder, not the user's ~/.cache.
# Test tiers (ctest -L): `unit` needs no GL context (the model, codegen, glslang, files, the CLI's
# commands that draw nothing: these suites pass with EGL made unavailable); `replay` starts the
# viewer under Xvfb; `gl` is the rest of fx_tests (the renderer, renders from the CLI). A new suite
# is `gl` until it is listed here. `scripts/test.sh --quick` runs `unit` and a few smoke tests.
set(FX_UNIT_SUITES
    Animation AtomicWrite AutoLayout AutosaveSchedule Autosaver BakeSchedule CanvasGeometry CheckpointFiles
    CliDocs CodeNodeEditor Codegen CodegenFragments CodegenTargets Diagnostics Docs DragSchedule DrawSizer EditorCamera
    EditorDocument EditorGroups EditorRecovery EditorReplay EmbeddedGraphs ExampleGraphs Extract ExtractedGraph
    FileListing Framing FuzzRegressions Glslang GroupFilesCli GroupFilesPaste GroupScope HardeningCaps HardeningCli
    HardeningDepth HardeningInMemory HardeningInts HardeningLinear HardeningNodeFiles HardeningNonFinite ImageOutput
    InputQueue JsonPositions KeyRouting KeyframeEdits LibraryIndex MeshIsosurface NewGraph NodeFileDiagnostics
    NodeFileFormat NodeLibrary NodePreview ParamRange ProgramValues ProgressiveSchedule ProgressiveState RenderJitter
    Schedule Shortcuts UserNodeFolder ValidationCache WebExport WebExposed WebglRules WebglTarget)
list(TRANSFORM FX_UNIT_SUITES APPEND ".*" OUTPUT_VARIABLE fx_unit_patterns)
list(JOIN fx_unit_patterns ":" fx_unit_filter)
set(fx_replay_filter "Viewer*.*:LibraryViewer.*")
set(fx_test_env "FXPLORER_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache")
gtest_discover_tests(fx_tests TEST_FILTER "${fx_unit_filter}" WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
                     DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS unit ENVIRONMENT "${fx_test_env}")
gtest_discover_tests(fx_tests TEST_FILTER "${fx_replay_filter}" WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
                     DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS replay ENVIRONMENT "${fx_test_env}")
gtest_discover_tests(fx_tests TEST_FILTER "*-${fx_unit_filter}:${fx_replay_filter}"
                     WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 LABELS gl ENVIRONMENT "${fx_test_env}")

# `cmake --install` into a temporary prefix, then the installed program run from there and from
# the prefix moved elsewhere (nothing names the build tree). scripts/test-package.sh does the same
# for the Debian package, as root.
add_test(NAME install_tree
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/install/test_install_tree.sh" "${PROJECT_BINARY_DIR}")
set_tests_properties(install_tree PROPERTIES LABELS "install;slow" TIMEOUT 240)

# The render farm for real (ctest -L slurm runs it alone): a single-node Slurm started by the
# script from a temporary slurm.conf (root: munged, slurmctld, slurmd), scripts/slurm-render.sh.
add_test(NAME slurm_render
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/slurm/test_slurm_render.sh" "$<TARGET_FILE:fxplorer>" "${PROJECT_SOURCE_DIR}")
set_tests_properties(slurm_render PROPERTIES LABELS "slurm;slow" TIMEOUT 180)
# The same script against a stub sbatch (no Slurm, no root): quoting of OUT_DIR in the job
# scripts, names it refuses, and the clone's fxplorer found without FXPLORER or PATH.
add_test(NAME slurm_script
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/slurm/test_slurm_script.sh" "$<TARGET_FILE:fxplorer>" "${PROJECT_SOURCE_DIR}")
set_tests_properties(slurm_script PROPERTIES LABELS gl TIMEOUT 120
                     ENVIRONMENT "FXPLORER_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache")

# The exported web page in Debian's headless Chromium (ctest -L web runs it alone): the page of
# `fxplorer export` against `fxplorer render`, driven by tests/web/drive_page.mjs (node).
add_executable(fx_web_tests web/test_web_page.cpp)
target_include_directories(fx_web_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(fx_web_tests PRIVATE fx_engine fx_warnings GTest::gtest_main PkgConfig::OIIO)
target_compile_definitions(fx_web_tests PRIVATE FX_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FX_BINARY="$<TARGET_FILE:fxplorer>")
add_dependencies(fx_web_tests fxplorer fxplorer-gl)
# One CTest test for the WebPage suite (not one per TEST): its tests share one browser run.
add_test(NAME web_page COMMAND fx_web_tests --gtest_filter=WebPage.* WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(web_page PROPERTIES LABELS "web;slow" TIMEOUT 300
                     ENVIRONMENT "FXPLORER_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache")
# Every example graph's page, one browser with FX_WEB_JOBS tabs (default half the cores): SwiftShader's
# compile of each shader is most of it (docs/web-export.md, "Tested in a real browser").
add_test(NAME web_every_graph COMMAND fx_web_tests --gtest_filter=EveryExampleGraph.*
         WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
set_tests_properties(web_every_graph PROPERTIES LABELS "web;slow" TIMEOUT 1500
                     ENVIRONMENT "FXPLORER_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/cache")
