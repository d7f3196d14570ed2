# SPDX-License-Identifier: MIT
# Google Benchmarks (Debian's libbenchmark-dev). Results and commands: docs/PERFORMANCE.md.
find_package(benchmark REQUIRED)
file(GLOB FX_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(src IN LISTS FX_BENCH_SOURCES)
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  target_link_libraries(${name} PRIVATE fx_engine fx_warnings benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE FX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
target_link_libraries(bench_editor PRIVATE fx_editor_model)
target_link_libraries(bench_scenes PRIVATE PkgConfig::EPOXY)  # its own Shadertoy-style GL host
target_link_libraries(bench_cone PRIVATE PkgConfig::EPOXY)    # the viewer's window framebuffer
