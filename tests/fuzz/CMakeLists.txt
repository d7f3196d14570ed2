# SPDX-License-Identifier: MIT
# libFuzzer harnesses (the fuzz preset; docs/fuzzing.md): fuzz_<name> for every input surface.
# The checks live in fuzz_checks.cpp, which the normal test build also compiles to replay
# tests/fuzz/regressions/ (tests/test_fuzz_regressions.cpp).
add_library(fx_fuzz_checks STATIC fuzz_checks.cpp)
target_include_directories(fx_fuzz_checks PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(fx_fuzz_checks PUBLIC fx_engine fx_editor_model PRIVATE fx_warnings)

foreach(harness graph node_file paste image group)
  add_executable(fuzz_${harness} fuzz_harness.cpp)
  target_compile_definitions(fuzz_${harness} PRIVATE FX_FUZZ_HARNESS="${harness}")
  target_link_libraries(fuzz_${harness} PRIVATE fx_fuzz_checks fx_warnings)
  target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
