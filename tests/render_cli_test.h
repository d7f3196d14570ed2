// SPDX-License-Identifier: MIT
#pragma once
// Shared by the CLI tests: a fresh folder per test and `fxplorer` run with its output captured
// (RenderCliTest: the render output tests, stderr only; FolderCliTest: run inside the folder,
// stdout and stderr apart, for export and extract).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "test_support.h"

namespace fx::test {

struct CliOutcome {
  int code = -1;
  std::string err;
};

class RenderCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("fx_out_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path path(const std::string& name) const { return dir_ / name; }

  // Writes `json` as a graph file in the folder; returns its path.
  std::string graph_file(const std::string& name, const std::string& json) const {
    std::ofstream(path(name)) << json;
    return path(name).string();
  }

  // Runs `fxplorer ARGS` (stdout discarded), its exit code and stderr.
  CliOutcome fxplorer(const std::string& args) const {
    const std::filesystem::path err = path("stderr.txt");
    const std::string command = "\"" FX_BINARY "\" " + args + " > /dev/null 2> \"" + err.string() + "\"";
    const int status = std::system(command.c_str());
    CliOutcome out;
    out.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    out.err = read_file_bytes(err);
    std::filesystem::remove(err);
    return out;
  }

  std::filesystem::path dir_;
};

// A fresh folder per test, named after the test, and `fxplorer ARGS` run inside it.
class FolderCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("fx_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Runs fxplorer with `args` in the test's folder; its exit code, stdout and stderr apart.
  int fxplorer(const std::string& args, std::string* out = nullptr, std::string* err = nullptr) {
    const std::string line = "cd '" + dir_.string() + "' && '" FX_BINARY "' " + args + " >stdout 2>stderr";
    const int status = std::system(line.c_str());
    if (out) *out = read_file_bytes(dir_ / "stdout");
    if (err) *err = read_file_bytes(dir_ / "stderr");
    std::filesystem::remove(dir_ / "stdout");
    std::filesystem::remove(dir_ / "stderr");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  std::filesystem::path dir_;
};

}  // namespace fx::test
