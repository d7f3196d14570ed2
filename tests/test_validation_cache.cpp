// SPDX-License-Identifier: MIT
// The record of shaders glslang accepted (engine/src/glsl/validation_cache.h): successes are
// recorded once per text and dialect, errors never, and switching it off writes nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "fx/glsl_validator.h"

namespace {

namespace fs = std::filesystem;

const std::string kValid = "#version 450 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";
const std::string kBroken = "#version 450 core\nout vec4 c;\nvoid main() { c = vec4(undeclared); }\n";
const std::string kShadertoyBody = "void mainImage(out vec4 c, in vec2 p) { c = vec4(p, 0.0, 1.0); }\n";

size_t files_below(const fs::path& dir) {
  size_t n = 0;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    n += it->is_regular_file();
  return n;
}

// Each test gets its own folders and puts the environment back.
class ValidationCache : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fx_validation_cache_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    save("FXPLORER_CACHE_DIR", saved_cache_dir_);
    save("XDG_CACHE_HOME", saved_xdg_);
    ::setenv("FXPLORER_CACHE_DIR", (dir_ / "cache").c_str(), 1);
  }
  void TearDown() override {
    restore("FXPLORER_CACHE_DIR", saved_cache_dir_);
    restore("XDG_CACHE_HOME", saved_xdg_);
    fs::remove_all(dir_);
  }
  static void save(const char* name, std::optional<std::string>& into) {
    if (const char* v = std::getenv(name)) into = v;
  }
  static void restore(const char* name, const std::optional<std::string>& value) {
    if (value) ::setenv(name, value->c_str(), 1);
    else ::unsetenv(name);
  }

  fs::path dir_;
  std::optional<std::string> saved_cache_dir_, saved_xdg_;
};

TEST_F(ValidationCache, AcceptedShaderIsRecordedOnceAndStaysAccepted) {
  EXPECT_TRUE(fx::validate_glsl(kValid, fx::GlslDialect::Desktop450).ok);
  EXPECT_EQ(files_below(dir_ / "cache"), 1u);
  EXPECT_TRUE(fx::validate_glsl(kValid, fx::GlslDialect::Desktop450).ok);
  EXPECT_EQ(files_below(dir_ / "cache"), 1u);
}

TEST_F(ValidationCache, ErrorsAreNeverRecordedAndAlwaysGlslangsOwn) {
  const fx::ValidationResult first = fx::validate_glsl(kBroken, fx::GlslDialect::Desktop450);
  ASSERT_FALSE(first.ok);
  ASSERT_FALSE(first.errors.empty());
  EXPECT_EQ(files_below(dir_ / "cache"), 0u);
  const fx::ValidationResult again = fx::validate_glsl(kBroken, fx::GlslDialect::Desktop450);
  ASSERT_FALSE(again.ok);
  ASSERT_EQ(again.errors.size(), first.errors.size());
  EXPECT_EQ(again.errors[0].line, 3);
  EXPECT_EQ(again.errors[0].message, first.errors[0].message);
}

TEST_F(ValidationCache, RecordIsPerTextAndDialect) {
  EXPECT_TRUE(fx::validate_glsl(kValid, fx::GlslDialect::Desktop450).ok);
  EXPECT_TRUE(fx::validate_glsl(kValid + "// one more line\n", fx::GlslDialect::Desktop450).ok);
  EXPECT_EQ(files_below(dir_ / "cache"), 2u);
  EXPECT_TRUE(fx::validate_glsl(kShadertoyBody, fx::GlslDialect::ShadertoyEs300).ok);
  EXPECT_EQ(files_below(dir_ / "cache"), 3u);
  // The same text as the other dialect is glslang's question again (and fails there).
  EXPECT_FALSE(fx::validate_glsl(kShadertoyBody, fx::GlslDialect::Desktop450).ok);
  EXPECT_EQ(files_below(dir_ / "cache"), 3u);
}

TEST_F(ValidationCache, EmptyCacheDirSwitchesItOffAndXdgIsTheDefault) {
  ::setenv("XDG_CACHE_HOME", (dir_ / "xdg").c_str(), 1);
  ::setenv("FXPLORER_CACHE_DIR", "", 1);
  EXPECT_TRUE(fx::validate_glsl(kValid, fx::GlslDialect::Desktop450).ok);
  EXPECT_EQ(files_below(dir_), 0u);
  ::unsetenv("FXPLORER_CACHE_DIR");
  EXPECT_TRUE(fx::validate_glsl(kValid, fx::GlslDialect::Desktop450).ok);
  EXPECT_EQ(files_below(dir_ / "xdg" / "fxplorer" / "valid-glsl"), 1u);
}

TEST_F(ValidationCache, UnwritableFolderOnlyMeansNoRecord) {
  ::setenv("FXPLORER_CACHE_DIR", "/proc/fxplorer-cannot-write-here", 1);
  EXPECT_TRUE(fx::validate_glsl(kValid, fx::GlslDialect::Desktop450).ok);
  EXPECT_FALSE(fx::validate_glsl(kBroken, fx::GlslDialect::Desktop450).ok);
}

}  // namespace
