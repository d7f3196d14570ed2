// SPDX-License-Identifier: MIT
// Replays every input in tests/fuzz/regressions/<harness>/ through that harness's checks
// (tests/fuzz/fuzz_checks.h), so the minimised inputs of fixed fuzz findings run in every build,
// with or without clang.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "fuzz_checks.h"
#include "fx/image_io.h"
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

// fuzz_image: an EXR header attribute claiming 1.2 GB in a 433-byte file made OpenEXR allocate
// 1.2 GB before finding the file short. The claim is refused before OpenEXR reads the header.
TEST(FuzzRegressions, ExrAttributeClaimingMoreThanTheFileIsRefusedFirst) {
  const std::filesystem::path file = kRegressions / "image/exr-attribute-claims-more-than-the-file.exr";
  try {
    (void)read_embedded_graph(file);
    ADD_FAILURE() << "read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("claims 1212747008 bytes; the file has 120 left"), std::string::npos)
        << e.what();
  }
  // Real EXR renders still give their graph.
  EXPECT_TRUE(read_embedded_graph(std::filesystem::path(FX_SOURCE_DIR) / "tests/fuzz/corpus/image/julia.exr"));
}

}  // namespace
}  // namespace fx::test
