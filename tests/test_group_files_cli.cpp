// SPDX-License-Identifier: MIT
// Group files and node folders through the real binary (issue 25): a shared graph naming a saved
// group the recipient does not have, a group file named like a built-in, a deep chain of group
// files, and a per-user node folder with a link loop or an unreadable part. Each was a segfault
// (exit 139, nothing printed), a hang or a raw "filesystem error"; each is now exit 2 with one
// line naming the file, the node and the pointer, or a warning naming the path while the command
// goes on. The core's side: tests/core/test_group_safety.cpp.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fx/graph_io.h"
#include "model/editor_document.h"
#include "test_support.h"

namespace {

namespace fs = std::filesystem;
using Lines = std::vector<std::string>;

struct CliRun {
  int code = -1;
  std::string out, err;
};

Lines split_lines(const std::string& text) {
  Lines out;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) out.push_back(line);
  return out;
}

std::string data_file(const std::string& name) { return std::string(FX_TEST_DATA_DIR) + "/groups/safety/" + name; }

std::string group_file(const std::string& name, const std::string& inner) {
  return R"({"format": "fxplorer-group", "version": 1, "name": ")" + name + R"(", "output": "s",
    "nodes": [{"id": "s", "type": ")" +
         inner + R"(", "position": [0, 0], "params": {}}], "links": []})";
}

std::string graph_using(const std::string& type) {
  return R"({"format": "fxplorer-graph", "version": 3, "output": "render", "nodes": [
    {"id": "top", "type": ")" +
         type + R"(", "position": [0, 0], "params": {}},
    {"id": "render", "type": "render", "position": [300, 0], "params": {}}],
    "links": [{"from": "top.out", "to": "render.scene"}]})";
}

class GroupFilesCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           (std::string("fx_group_cli_") + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(user_nodes());
    // Every command loads $XDG_DATA_HOME/fxplorer/nodes: this test's, never the user's.
    fs::permissions(dir_, fs::perms::all);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(user_nodes() / "locked", fs::perms::owner_all, ec);
    fs::remove_all(dir_, ec);
  }
  fs::path user_nodes() const { return dir_ / "data" / "fxplorer" / "nodes"; }
  std::string write(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }
  // `prefix` runs before the binary (e.g. to drop root's rights).
  CliRun fxplorer(const std::string& args, const std::string& prefix = "") {
    const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
    const std::string line = prefix + " env -u FXPLORER_NODES XDG_DATA_HOME=" + (dir_ / "data").string() +
                             " XDG_CACHE_HOME=" + (dir_ / "cache").string() + " " + FX_BINARY + " " + args + " >" +
                             out.string() + " 2>" + err.string() + " </dev/null";
    const int status = std::system(line.c_str());
    CliRun r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, fx::test::read_file_bytes(out),
             fx::test::read_file_bytes(err)};
    fs::remove(out);
    fs::remove(err);
    return r;
  }
  fs::path dir_;
};

TEST_F(GroupFilesCli, MissingSavedGroupIsExitTwoWithOneLineForEveryCommand) {
  const std::string graph = data_file("unknown-saved-group.json");
  const std::string expected = graph +
                               ": node 'blob' at /nodes/0/type: unknown node type 'my_blob': a saved group "
                               "(group_hash 0123456789abcdef) that is not installed here; get its group file "
                               "my_blob.json from whoever sent the graph and put it in " +
                               user_nodes().string() + " (or pass its folder with --nodes DIR)";
  // view: the graph is loaded (load_graph_file, as File > Open does) before a window opens.
  for (const std::string& command :
       {"check " + graph, "compile " + graph + " -o " + (dir_ / "out.frag").string(),
        "render " + graph + " -o " + (dir_ / "out.png").string() + " --size 16x9 --samples 1",
        "export " + graph + " -o " + (dir_ / "page.html").string(), "view " + graph}) {
    const CliRun r = fxplorer(command);
    EXPECT_EQ(r.code, 2) << command << "\n" << r.err;  // was 139 (segfault), nothing printed
    EXPECT_EQ(split_lines(r.err), Lines{expected}) << command;
  }
  EXPECT_FALSE(fs::exists(dir_ / "out.png"));
  EXPECT_FALSE(fs::exists(dir_ / "out.frag"));
}

TEST_F(GroupFilesCli, ChangedGroupFileIsExitTwoWithOneLine) {
  write(user_nodes() / "my_blob.json", group_file("my_blob", "sphere"));
  const CliRun r = fxplorer("check " + data_file("unknown-saved-group.json"));
  EXPECT_EQ(r.code, 2);
  const Lines lines = split_lines(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_NE(lines[0].find("node 'blob' at /nodes/0/group_hash: group 'my_blob' has changed since this graph was saved"),
            std::string::npos)
      << lines[0];
}

TEST_F(GroupFilesCli, GroupFileNamedLikeABuiltInIsAWarningAndSpheresStillWork) {
  // Was: every graph with a sphere crashed (flatten recursed forever), in every command.
  fs::copy_file(data_file("sphere.json"), user_nodes() / "sphere.json");
  const std::string graph = write(dir_ / "ball.json", graph_using("sphere"));
  const CliRun r = fxplorer("compile " + graph + " -o " + (dir_ / "out.frag").string());
  EXPECT_EQ(r.code, 0) << r.err;
  const Lines lines = split_lines(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_TRUE(lines[0].starts_with("warning: " + (user_nodes() / "sphere.json").string() +
                                   ": at /name: group 'sphere' uses the node type 'sphere'"))
      << lines[0];
  EXPECT_TRUE(fs::exists(dir_ / "out.frag"));
}

TEST_F(GroupFilesCli, LinkLoopsInTheUserNodeFolderAreWarningsAndCommandsGoOn) {
  // Was: "fxplorer: filesystem error: status: Too many levels of symbolic links", exit 1, in
  // every command (the user folder is loaded by all of them).
  fs::create_symlink("self", user_nodes() / "self");
  fs::create_symlink(".", user_nodes() / "again");
  write(user_nodes() / "zz" / "mine.json", group_file("mine", "sphere"));
  const std::string graph = write(dir_ / "mine.json", graph_using("mine"));
  const CliRun r = fxplorer("compile " + graph + " -o " + (dir_ / "out.frag").string());
  EXPECT_EQ(r.code, 0) << r.err;
  const Lines lines = split_lines(r.err);
  ASSERT_EQ(lines.size(), 2u) << r.err;
  EXPECT_TRUE(lines[0].starts_with("warning: " + (user_nodes() / "again").string() + ": leads back to a folder"))
      << lines[0];
  EXPECT_TRUE(lines[1].starts_with("warning: " + (user_nodes() / "self").string() +
                                   ": a symbolic link that leads nowhere (Too many levels of symbolic links)"))
      << lines[1];
  EXPECT_EQ(r.err.find("filesystem error"), std::string::npos);
}

TEST_F(GroupFilesCli, AnUnreadableFolderIsOneWarningAndTheFilesAfterItLoad) {
  // Was silent, and the files after it were dropped: "unknown node type 'last_one'".
  write(user_nodes() / "locked" / "hidden.json", group_file("hidden", "sphere"));
  write(user_nodes() / "zz" / "last_one.json", group_file("last_one", "sphere"));
  fs::permissions(user_nodes() / "locked", fs::perms::none);
  const std::string graph = write(dir_ / "last.json", graph_using("last_one"));
  // Root reads any folder: run as nobody there.
  const std::string as_user = ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups" : "";
  const CliRun r = fxplorer("check " + graph, as_user);
  EXPECT_EQ(r.code, 2) << r.err;  // check counts a skipped node file or folder as a problem
  EXPECT_NE(r.out.find(graph + ": ok"), std::string::npos) << r.out << r.err;
  EXPECT_EQ(split_lines(r.err), Lines{"warning: " + (user_nodes() / "locked").string() +
                                      ": cannot read this folder (Permission denied); what it holds is skipped"});
}

TEST_F(GroupFilesCli, AChainDeeperThanTheLimitIsOneLine) {
  const int depth = 100;
  for (int k = 0; k < depth; ++k)
    write(user_nodes() / ("g" + std::to_string(k) + ".json"),
          group_file("g" + std::to_string(k), k + 1 < depth ? "g" + std::to_string(k + 1) : "sphere"));
  const std::string graph = write(dir_ / "deep.json", graph_using("g0"));
  const CliRun r = fxplorer("check " + graph);
  EXPECT_EQ(r.code, 2);
  const Lines lines = split_lines(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_TRUE(lines[0].starts_with(graph +
                                   ": node 'top' at /nodes/0: groups nest more than 64 levels deep here (g0 > g1 > g2 "
                                   "> ... (59 more) > g62 > g63 > g64); a graph may nest groups 64 levels at most"))
      << lines[0];
}

TEST(GroupFilesPaste, APastedNodeOfAMissingSavedGroupIsRefused) {
  // Validation said nothing about it, so the paste was accepted and the next shader build read
  // its null definition.
  const fx::NodeLibrary library = fx::NodeLibrary::builtin();
  fx::editor::EditorDocument doc(
      library, fx::load_graph_file(std::string(FX_SOURCE_DIR) + "/graphs/examples/mandelbulb.json", library));
  const std::string before = fx::serialize_graph(doc.graph());
  const std::string clip = R"({"nodes": [{"id": "blob", "type": "my_blob", "group_hash": "0123456789abcdef",
                                          "position": [0, 0], "params": {}}], "links": []})";
  EXPECT_ANY_THROW(doc.apply(fx::editor::Paste{clip}));
  EXPECT_EQ(fx::serialize_graph(doc.graph()), before);
}

}  // namespace
