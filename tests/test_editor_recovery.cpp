// SPDX-License-Identifier: MIT
// Recovery files without a window: this process's autosave is never offered to itself, files of
// processes that are gone are, newest first, and anything unreadable is skipped.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "model/recovery.h"

namespace {

namespace fs = std::filesystem;
using fx::editor::orphaned_recoveries;
using fx::editor::RecoveryFile;
using fx::editor::remove_dead_temporaries;

// The pid of a process that has exited (and been reaped), so no process runs with it.
long finished_pid() {
  pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

void write_recovery(const fs::path& file, long pid, long long saved_at, const std::string& graph) {
  nlohmann::json j;
  j["format"] = "fxplorer-recovery";
  j["document"] = "/somewhere/g.json";
  j["pid"] = pid;
  j["saved_at"] = saved_at;
  j["graph"] = graph;
  std::ofstream(file) << j.dump();
}

TEST(EditorRecovery, OffersOnlyTheFilesOfProcessesThatAreGone) {
  const fs::path dir = fs::temp_directory_path() / ("fx_recovery_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  RecoveryFile mine(dir);
  mine.write("g.json", "{\"mine\": true}");
  ASSERT_TRUE(fs::exists(mine.path()));
  EXPECT_TRUE(orphaned_recoveries(dir).empty()) << "this process's own autosave is not a crash";

  const long gone = finished_pid();
  write_recovery(dir / "recovery-1.json", gone, 100, "older");
  write_recovery(dir / "recovery-2.json", gone, 200, "newer");
  write_recovery(dir / "recovery-3.json", static_cast<long>(::getppid()), 300, "a live process's");
  std::ofstream(dir / "recovery-4.json") << "{ not json";
  std::ofstream(dir / "notes.json") << "{}";
  auto found = orphaned_recoveries(dir);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0].graph_text, "newer") << "newest first";
  EXPECT_EQ(found[1].graph_text, "older");
  EXPECT_EQ(found[0].document, fs::path("/somewhere/g.json"));
  EXPECT_EQ(found[0].pid, gone);

  // A crash between writing a temporary and renaming it: the dead writer's temporary goes, a
  // live one's (this process's) stays.
  const std::string tmp_dead = ".recovery-" + std::to_string(gone) + ".json.tmp" + std::to_string(gone) + "-3";
  const std::string tmp_live = ".recovery-9.json.tmp" + std::to_string(::getpid()) + "-0";
  std::ofstream(dir / tmp_dead) << "{";
  std::ofstream(dir / tmp_live) << "{";
  std::ofstream(dir / ".recovery-1.json.tmpXY-1") << "{";
  EXPECT_EQ(remove_dead_temporaries(dir), 1);
  EXPECT_FALSE(fs::exists(dir / tmp_dead));
  EXPECT_TRUE(fs::exists(dir / tmp_live));
  EXPECT_TRUE(fs::exists(dir / ".recovery-1.json.tmpXY-1")) << "not a pid: left alone";
  EXPECT_EQ(orphaned_recoveries(dir).size(), 2u) << "the recovery files themselves stay";

  mine.remove();
  EXPECT_FALSE(fs::exists(mine.path()));
  EXPECT_FALSE(mine.written());
  fs::remove_all(dir);
}

TEST(EditorRecovery, WritesTheDocumentPathAbsolute) {
  const fs::path dir = fs::temp_directory_path() / ("fx_recovery_abs_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  RecoveryFile mine(dir);
  mine.write("g.json", "{}");
  std::ifstream in(mine.path());
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(fs::path(j["document"].get<std::string>()), fs::absolute("g.json").lexically_normal());
  EXPECT_EQ(j["pid"].get<long>(), static_cast<long>(::getpid()));
  fs::remove_all(dir);
}

}  // namespace
