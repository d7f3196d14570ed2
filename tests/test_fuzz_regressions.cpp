// Replays every input in tests/fuzz/regressions/<harness>/ through that harness's checks
// (tests/fuzz/fuzz_checks.h), so the minimised inputs of fixed fuzz findings run in every build,
// with or without clang.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "fuzz_checks.h"
#include "test_support.h"

namespace fx::test {
namespace {

const std::filesystem::path kRegressions = std::filesystem::path(FX_SOURCE_DIR) / "tests/fuzz/regressions";

TEST(FuzzRegressions, EveryKeptInputPassesItsHarnessChecks) {
  for (const char* harness : fuzz::kHarnessNames) {
    const std::filesystem::path dir = kRegressions / harness;
    if (!std::filesystem::exists(dir)) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (!entry.is_regular_file()) continue;
      EXPECT_NO_THROW(fuzz::check_by_harness(harness, read_file_bytes(entry.path())))
          << harness << " regression " << entry.path().filename();
    }
  }
}

// Every folder under regressions/ names a harness, so no kept input is silently skipped.
TEST(FuzzRegressions, EveryFolderNamesAHarness) {
  for (const auto& entry : std::filesystem::directory_iterator(kRegressions)) {
    if (!entry.is_directory()) continue;
    const std::string name = entry.path().filename().string();
    bool known = false;
    for (const char* harness : fuzz::kHarnessNames) known = known || name == harness;
    EXPECT_TRUE(known) << entry.path();
  }
}

// The seed corpora pass too: a seed that failed would stop every fuzz run at its first input.
TEST(FuzzRegressions, EverySeedPassesItsHarnessChecks) {
  for (const char* harness : fuzz::kHarnessNames)
    for (const auto& entry :
         std::filesystem::directory_iterator(std::filesystem::path(FX_SOURCE_DIR) / "tests/fuzz/corpus" / harness))
      EXPECT_NO_THROW(fuzz::check_by_harness(harness, read_file_bytes(entry.path()))) << entry.path();
}

}  // namespace
}  // namespace fx::test
