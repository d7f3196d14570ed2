// SPDX-License-Identifier: MIT
// Group files and node folders from someone else (issue 25): a saved group the library does not
// have, a group file named like a type it uses, cycles, chains deeper than kMaxGroupDepth, and
// node folders with link loops and unreadable parts. Each was a crash, a hang or a raw
// exception; each is now a diagnostic or a warning. The CLI's side (exit codes, one line each):
// tests/test_group_files_cli.cpp.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "fx/codegen.h"
#include "fx/folder_scan.h"
#include "fx/graph_io.h"
#include "fx/group.h"

namespace {

namespace fs = std::filesystem;

const fx::NodeLibrary& library() {
  static const fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  return lib;
}

std::string data_file(const std::string& name) {
  std::ifstream in(std::string(FX_TEST_DATA_DIR) + "/groups/safety/" + name, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_FALSE(text.str().empty()) << name;
  return text.str();
}

std::vector<fx::Diagnostic> load_problems(const std::string& json, const fx::NodeLibrary& lib = library()) {
  try {
    fx::parse_graph(json, "g.json", lib);
  } catch (const fx::InputError& e) {
    return e.diagnostics();
  }
  return {};
}

// A graph of one node of `type` (an sdf) into a render node.
std::string graph_using(const std::string& type, const std::string& extra = "") {
  return R"({"format": "fxplorer-graph", "version": 3, "output": "render", "nodes": [
    {"id": "top", "type": ")" +
         type + "\"" + extra + R"(, "position": [0, 0], "params": {}},
    {"id": "render", "type": "render", "position": [300, 0], "params": {}}],
    "links": [{"from": "top.out", "to": "render.scene"}]})";
}

// A group file `name` whose one inner node is of type `inner` (an sdf without required inputs).
std::string group_file(const std::string& name, const std::string& inner) {
  return R"({"format": "fxplorer-group", "version": 1, "name": ")" + name + R"(", "output": "s",
    "nodes": [{"id": "s", "type": ")" +
         inner + R"(", "position": [0, 0], "params": {}}], "links": []})";
}

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() /
            ("fx_group_safety_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
             std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(path_ / "locked", fs::perms::owner_all, ec);
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  fs::path write(const std::string& name, const std::string& text) const {
    fs::create_directories((path_ / name).parent_path());
    std::ofstream(path_ / name, std::ios::binary) << text;
    return path_ / name;
  }

 private:
  fs::path path_;
};

fx::NodeLibrary library_with(const fs::path& dir, std::vector<fx::Diagnostic>& problems) {
  fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  lib.add_directory(dir, problems);
  return lib;
}

std::string all(const std::vector<fx::Diagnostic>& problems) {
  std::string out;
  for (const auto& d : problems) out += d.to_string() + "\n";
  return out;
}

// ---- A saved group the recipient does not have

TEST(GroupSafety, UnknownSavedGroupIsOneDiagnosticWithTheRemedy) {
  // Was a segfault in check, render and the viewer's File > Open: validation skipped the node
  // (no definition, nothing reported) and the passes read its null definition.
  const auto found = load_problems(data_file("unknown-saved-group.json"));
  ASSERT_EQ(found.size(), 1u) << all(found);
  EXPECT_EQ(found[0].kind, fx::DiagnosticKind::UnknownNodeType);
  EXPECT_EQ(found[0].node_id, "blob");
  EXPECT_EQ(found[0].pointer, "/nodes/0/type");
  EXPECT_NE(found[0].message.find("unknown node type 'my_blob'"), std::string::npos) << found[0].message;
  EXPECT_NE(found[0].message.find("my_blob.json"), std::string::npos) << found[0].message;
  EXPECT_NE(found[0].message.find(fx::user_node_folder().string()), std::string::npos) << found[0].message;
}

TEST(GroupSafety, UnknownSavedGroupInsideAnInlineGroupIsNamedByItsPath) {
  const std::string text = R"({"format": "fxplorer-graph", "version": 3, "output": "render", "nodes": [
    {"id": "outer", "type": "group", "position": [0, 0], "params": {}, "group": {
      "output": "blob", "nodes": [{"id": "blob", "type": "my_blob", "group_hash": "0123456789abcdef",
                                  "position": [0, 0], "params": {}}], "links": []}},
    {"id": "render", "type": "render", "position": [300, 0], "params": {}}],
    "links": [{"from": "outer.out", "to": "render.scene"}]})";
  const auto found = load_problems(text);
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found[0].node_id, "outer/blob");
  EXPECT_EQ(found[0].pointer, "/nodes/0/group/nodes/0/type");
  EXPECT_EQ(found[0].kind, fx::DiagnosticKind::UnknownNodeType);
}

TEST(GroupSafety, GeneratorRefusesAnInMemoryGraphWithAMissingSavedGroup) {
  // The editor and the web export build graphs in memory: the generator validates them too.
  fx::Graph g = fx::parse_graph(graph_using("sphere"), "g.json", library());
  g.find("top")->type = "my_blob";
  g.find("top")->group_hash = "0123456789abcdef";
  try {
    fx::generate_shader(g, library());
    FAIL() << "a graph with a missing group generated";
  } catch (const fx::InputError& e) {
    EXPECT_EQ(e.diagnostics().front().kind, fx::DiagnosticKind::UnknownNodeType);
  }
}

TEST(GroupSafety, ChangedGroupFileIsOneDiagnosticNamingBothHashes) {
  TempDir dir;
  dir.write("mine.json", group_file("mine", "sphere"));
  std::vector<fx::Diagnostic> problems;
  const fx::NodeLibrary lib = library_with(dir.path(), problems);
  ASSERT_TRUE(problems.empty()) << all(problems);
  const auto found = load_problems(graph_using("mine", R"(, "group_hash": "0123456789abcdef")"), lib);
  ASSERT_EQ(found.size(), 1u) << all(found);
  EXPECT_EQ(found[0].pointer, "/nodes/0/group_hash");
  EXPECT_NE(found[0].message.find("0123456789abcdef"), std::string::npos);
  EXPECT_NE(found[0].message.find(lib.find("mine")->group_hash), std::string::npos);
}

// ---- Groups that would contain themselves

TEST(GroupSafety, GroupFileNamedLikeABuiltInItUsesIsRefusedAndTheBuiltInStays) {
  // sphere.json holding a sphere replaced the built-in sphere with a group whose inner sphere was
  // that group: flatten_level recursed until the stack ran out, in every graph with a sphere.
  TempDir dir;
  dir.write("sphere.json", data_file("sphere.json"));
  std::vector<fx::Diagnostic> problems;
  const fx::NodeLibrary lib = library_with(dir.path(), problems);
  ASSERT_EQ(problems.size(), 1u) << all(problems);
  EXPECT_EQ(problems[0].kind, fx::DiagnosticKind::Cycle);
  EXPECT_EQ(problems[0].file, (dir.path() / "sphere.json").string());
  EXPECT_NE(problems[0].message.find("cannot contain itself"), std::string::npos) << problems[0].message;
  ASSERT_NE(lib.find("sphere"), nullptr);
  EXPECT_FALSE(lib.find("sphere")->group) << "the built-in sphere was replaced";
  const fx::Graph g = fx::parse_graph(graph_using("sphere"), "g.json", lib);
  EXPECT_NE(fx::generate_shader(g, lib).source.find("sphere"), std::string::npos);
}

TEST(GroupSafety, GroupFilesThatShadowEachOthersTypesAreACycle) {
  // box.json uses my_a, my_a.json uses box: once box is the group, box > my_a > box > ...
  TempDir dir;
  dir.write("box.json", group_file("box", "my_a"));
  dir.write("my_a.json", group_file("my_a", "box"));
  std::vector<fx::Diagnostic> problems;
  const fx::NodeLibrary lib = library_with(dir.path(), problems);
  ASSERT_EQ(problems.size(), 2u) << all(problems);
  for (const auto& d : problems) EXPECT_EQ(d.kind, fx::DiagnosticKind::Cycle) << d.to_string();
  EXPECT_FALSE(lib.find("box")->group);
  EXPECT_EQ(lib.find("my_a"), nullptr);
}

TEST(GroupSafety, AGroupInALaterFolderThatWouldCloseACycleIsRefused) {
  // my_a (first folder) uses the built-in box; box.json (a later folder) uses my_a.
  TempDir dir;
  dir.write("one/my_a.json", group_file("my_a", "box"));
  dir.write("two/box.json", group_file("box", "my_a"));
  fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  std::vector<fx::Diagnostic> problems;
  lib.add_directory(dir.path() / "one", problems);
  ASSERT_TRUE(problems.empty()) << all(problems);
  lib.add_directory(dir.path() / "two", problems);
  ASSERT_EQ(problems.size(), 1u) << all(problems);
  EXPECT_EQ(problems[0].file, (dir.path() / "two" / "box.json").string());
  EXPECT_EQ(problems[0].kind, fx::DiagnosticKind::Cycle);
  EXPECT_NO_THROW(fx::generate_shader(fx::parse_graph(graph_using("my_a"), "g.json", lib), lib));
}

TEST(GroupSafety, FlattenRefusesALibraryGroupThatContainsItself) {
  // A library built with add() skips the folder's checks: flattening has its own.
  fx::NodeLibrary lib = fx::NodeLibrary::builtin();
  auto loop = std::make_shared<fx::Group>();
  loop->name = "loopy";
  loop->graph.output = "s";
  loop->graph.nodes.push_back({"s", "loopy", {}, {0, 0}});
  fx::NodeDef def = *lib.find("sphere");
  def.name = "loopy";
  def.group = loop;
  lib.add(def);
  const fx::Graph g = fx::parse_graph(graph_using("loopy"), "g.json", lib);
  try {
    fx::generate_shader(g, lib);
    FAIL() << "a group that contains itself generated";
  } catch (const fx::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    const fx::Diagnostic& d = e.diagnostics()[0];
    EXPECT_EQ(d.kind, fx::DiagnosticKind::Cycle);
    EXPECT_EQ(d.node_id, "top");
    EXPECT_EQ(d.pointer, "/nodes/0");
    EXPECT_NE(d.message.find("group 'loopy' contains itself (loopy > loopy)"), std::string::npos) << d.message;
  }
}

// ---- Chains of group files

// g<k>.json uses g<k+1>, the last one a sphere: a graph using g0 nests `depth` groups.
void write_chain(const TempDir& dir, int depth) {
  for (int k = 0; k < depth; ++k)
    dir.write("g" + std::to_string(k) + ".json",
              group_file("g" + std::to_string(k), k + 1 < depth ? "g" + std::to_string(k + 1) : "sphere"));
}

TEST(GroupSafety, GroupsNestUpToTheLimitAndOneMoreIsADiagnostic) {
  TempDir dir;
  write_chain(dir, fx::kMaxGroupDepth + 1);
  std::vector<fx::Diagnostic> problems;
  const fx::NodeLibrary lib = library_with(dir.path(), problems);
  ASSERT_TRUE(problems.empty()) << all(problems);
  // g1 nests exactly kMaxGroupDepth groups: it flattens to the sphere inside.
  const fx::GeneratedShader at_limit = fx::generate_shader(fx::parse_graph(graph_using("g1"), "g.json", lib), lib);
  EXPECT_NE(at_limit.source.find("] sphere"), std::string::npos);
  try {
    fx::generate_shader(fx::parse_graph(graph_using("g0"), "g.json", lib), lib);
    FAIL() << "groups " << fx::kMaxGroupDepth + 1 << " deep generated";
  } catch (const fx::InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    const fx::Diagnostic& d = e.diagnostics()[0];
    EXPECT_EQ(d.node_id, "top");
    EXPECT_EQ(d.pointer, "/nodes/0");
    EXPECT_NE(d.message.find("groups nest more than " + std::to_string(fx::kMaxGroupDepth) +
                             " levels deep here (g0 > g1 > g2 > ..."),
              std::string::npos)
        << d.message;
  }
}

TEST(GroupSafety, SevenThousandNestedGroupFilesLoadAndAreRefusedWithoutOverflowingTheStack) {
  // Was a stack overflow in flatten_level (and cubic rounds in add_group_files). Generated here,
  // not committed: 7 000 small files.
  TempDir dir;
  write_chain(dir, 7000);
  const auto start = std::chrono::steady_clock::now();
  std::vector<fx::Diagnostic> problems;
  const fx::NodeLibrary lib = library_with(dir.path(), problems);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(problems.empty()) << all(problems).substr(0, 2000);
  EXPECT_NE(lib.find("g0"), nullptr);
  std::cout << "7000 chained group files loaded in " << seconds << " s\n";
  try {
    fx::generate_shader(fx::parse_graph(graph_using("g0"), "g.json", lib), lib);
    FAIL() << "7000 nested groups generated";
  } catch (const fx::InputError& e) {
    EXPECT_NE(e.diagnostics().front().message.find("groups nest more than"), std::string::npos);
  }
}

// ---- Node folders

TEST(GroupSafety, LinkLoopsInANodeFolderAreOneWarningEachAndTheRestLoads) {
  // A link to itself stopped every command with a raw "filesystem error".
  TempDir dir;
  fs::create_symlink("self", dir.path() / "self");         // ELOOP
  fs::create_symlink(".", dir.path() / "again");           // a folder loop
  fs::create_symlink("missing", dir.path() / "dangling");  // leads nowhere
  dir.write("zz/mine.json", group_file("mine", "sphere"));
  std::vector<fx::Diagnostic> problems;
  const fx::NodeLibrary lib = library_with(dir.path(), problems);
  ASSERT_EQ(problems.size(), 3u) << all(problems);
  std::set<std::string> named;
  for (const auto& d : problems) {
    EXPECT_EQ(d.kind, fx::DiagnosticKind::Io);
    EXPECT_NE(d.message.find("skipped"), std::string::npos) << d.message;
    named.insert(d.file);
  }
  EXPECT_EQ(named, (std::set<std::string>{(dir.path() / "self").string(), (dir.path() / "again").string(),
                                          (dir.path() / "dangling").string()}));
  EXPECT_NE(lib.find("mine"), nullptr) << "the files after the loop were dropped";
}

TEST(GroupSafety, LinkedFoldersAreFollowedOnce) {
  TempDir dir;
  dir.write("real/mine.json", group_file("mine", "sphere"));
  fs::create_directories(dir.path() / "nodes");
  fs::create_directory_symlink(dir.path() / "real", dir.path() / "nodes" / "shared");
  const fx::FolderScan scan = fx::scan_folder(dir.path() / "nodes", {".json"});
  EXPECT_TRUE(scan.problems.empty()) << all(scan.problems);
  ASSERT_EQ(scan.files.size(), 1u);
  EXPECT_EQ(scan.files[0], dir.path() / "nodes" / "shared" / "mine.json");
}

TEST(GroupSafety, AnUnreadableFolderIsOneWarningAndTheFilesAfterItLoad) {
  // Was silent, and every file after the folder was dropped: the user saw "unknown node type".
  TempDir dir;
  dir.write("a.json", group_file("first_one", "sphere"));
  dir.write("locked/hidden.json", group_file("hidden", "sphere"));
  dir.write("zz/last.json", group_file("last_one", "sphere"));
  fs::permissions(dir.path() / "locked", fs::perms::none);
  // Root reads any folder: the scan runs as nobody in a child process there.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    if (::geteuid() == 0 && (::setresgid(65534, 65534, 65534) != 0 || ::setresuid(65534, 65534, 65534) != 0))
      ::_exit(10);
    std::vector<fx::Diagnostic> problems;
    const fx::NodeLibrary lib = library_with(dir.path(), problems);
    int code = 0;
    if (problems.size() != 1) code = 11;
    else if (problems[0].file != (dir.path() / "locked").string()) code = 12;
    else if (problems[0].message.find("cannot read this folder") == std::string::npos) code = 13;
    else if (!lib.find("first_one") || !lib.find("last_one")) code = 14;
    else if (lib.find("hidden")) code = 15;
    if (code) std::fprintf(stderr, "%s", all(problems).c_str());
    ::_exit(code);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "10 no setuid, 11 not one warning, 12 wrong path, 13 wrong message, "
                                       "14 files after it dropped, 15 read anyway";
}

}  // namespace
