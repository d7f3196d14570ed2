// SPDX-License-Identifier: MIT
// One libFuzzer entry point, built once per harness with FX_FUZZ_HARNESS naming the check
// (tests/fuzz/CMakeLists.txt). An exception escaping the check ends the run as a crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fx::fuzz::check_by_harness(FX_FUZZ_HARNESS, std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
