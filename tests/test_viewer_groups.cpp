// SPDX-License-Identifier: MIT
// The replayed-input group test (issue 15, "Done when"): through the real UI at
// 1920x1080, the composed Mandelbox's fold chain is box-selected, grouped with a Ctrl+G tap, a
// param exposed with the inspector's box, the group entered and left with Tab, saved as a node
// (the name typed right after the popup opens) into the per-user node folder, and the new node
// added from the add menu to another graph, connected, saved. Asserts on the saved files and on
// renders of them through the engine. Coordinates: tests/viewer/groups.replay.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "fx/group.h"
#include "render_test_support.h"
#include "viewer_process.h"

namespace {

namespace fs = std::filesystem;

std::string text_of(const fs::path& p) { return fx::test::file_text(p); }

// `fxplorer view ARGS` under a 1920x1080 Xvfb in `dir`, its XDG folders (data: the per-user
// node folder "save group as node" writes to) under `xdg`; stderr in `log`.
int view_in(const fs::path& dir, const fs::path& xdg, const std::string& args, std::string& log) {
  return fx::test::run_view_in(dir, xdg, args, log);
}

const nlohmann::json* node_with(const nlohmann::json& graph, const std::string& key, const std::string& value) {
  for (const auto& n : graph["nodes"])
    if (n[key] == value) return &n;
  return nullptr;
}

fx::Image picture(const fx::Graph& g, const fx::NodeLibrary& library) {
  return fx::test::render_shader(fx::generate_shader(g, library), 48, 32, 1);
}

TEST(ViewerGroups, ReplayGroupsTheFoldChainSavesItAsANodeAndUsesItInAnotherGraph) {
  ASSERT_EQ(std::system("command -v xvfb-run >/dev/null 2>&1"), 0) << "scripts/install-deps.sh installs xvfb";
  const fs::path dir = fs::temp_directory_path() / ("fx_viewer_groups_" + std::to_string(::getpid()));
  const fs::path xdg = dir.string() + "-xdg";
  fs::remove_all(dir);
  fs::remove_all(xdg);
  fs::create_directories(dir);
  const std::string source = FX_SOURCE_DIR "/graphs/composed/mandelbox-from-folds.json";
  fs::copy_file(source, dir / "u.json");  // grouped and the group undone
  fs::copy_file(source, dir / "g.json");  // grouped, exposed, saved as a node
  // h.json: the same Mandelbox without its fold chain (iterate's steps unlinked).
  auto h = nlohmann::json::parse(text_of(source));
  const std::set<std::string> chain{"boxfold", "spherefold", "scaleadd"};
  auto in_chain = [&](const std::string& end) { return chain.count(end.substr(0, end.find('.'))) > 0; };
  nlohmann::json nodes = nlohmann::json::array(), links = nlohmann::json::array();
  for (const auto& n : h["nodes"])
    if (!chain.count(n["id"])) nodes.push_back(n);
  for (const auto& l : h["links"])
    if (!in_chain(l["from"]) && !in_chain(l["to"])) links.push_back(l);
  h["nodes"] = nodes;
  h["links"] = links;
  std::ofstream(dir / "h.json") << h.dump(2);

  std::string log;
  const int rc = view_in(dir, xdg,
                         "u.json --size 1920x1080 --samples 1 --no-previews --no-bake --replay '" FX_SOURCE_DIR
                         "/tests/viewer/groups.replay'",
                         log);
  ASSERT_EQ(rc, 0) << log;

  const fx::NodeLibrary& builtin = fx::test::builtin_library();
  // Undo of the group gives the file's graph back exactly; saving names the viewer as its generator.
  fx::Graph saved = fx::load_graph_file(dir / "u.json", builtin);
  EXPECT_EQ(saved.generator, "fxplorer " FX_VERSION_FOR_TESTS);
  saved.generator.clear();
  EXPECT_EQ(fx::serialize_graph(saved), fx::serialize_graph(fx::load_graph_file(source, builtin))) << log;

  // The group file in the per-user folder, with the exposed param.
  const fs::path file = xdg / "data/fxplorer/nodes/mbox_step.json";
  ASSERT_TRUE(fs::exists(file)) << log;
  const fx::Group group = fx::parse_group_file(text_of(file), file.string());
  ASSERT_EQ(group.params.size(), 1u) << text_of(file);
  EXPECT_EQ(group.params[0].to, (fx::Endpoint{"scaleadd", "scale"}));
  EXPECT_EQ(group.graph.nodes.size(), 3u);

  // g.json: the group became an instance of the library node, its hash recorded.
  const auto g = nlohmann::json::parse(text_of(dir / "g.json"));
  const nlohmann::json* instance = node_with(g, "type", "mbox_step");
  ASSERT_NE(instance, nullptr) << g.dump(1);
  EXPECT_EQ((*instance)["group_hash"], fx::group_hash(group));
  EXPECT_EQ(node_with(g, "id", "boxfold"), nullptr);

  // h.json: the new node added from the add menu, linked into iterate's steps.
  const auto saved_h = nlohmann::json::parse(text_of(dir / "h.json"));
  const nlohmann::json* added = node_with(saved_h, "type", "mbox_step");
  ASSERT_NE(added, nullptr) << saved_h.dump(1) << log;
  bool linked = false;
  for (const auto& l : saved_h["links"])
    linked |= l["from"] == (*added)["id"].get<std::string>() + ".out" && l["to"] == "fractal.steps";
  EXPECT_TRUE(linked) << saved_h.dump(1);

  // Both graphs render exactly as the ungrouped Mandelbox.
  fx::NodeLibrary library = fx::NodeLibrary::builtin();
  std::vector<fx::Diagnostic> problems;
  library.add_directory(file.parent_path(), problems);
  ASSERT_TRUE(problems.empty()) << problems[0].to_string();
  const fx::Image reference = picture(fx::load_graph_file(source, builtin), builtin);
  for (const fs::path& grouped : {dir / "g.json", dir / "h.json"}) {
    const fx::Image image = picture(fx::load_graph_file(grouped, library), library);
    ASSERT_EQ(image.rgba.size(), reference.rgba.size());
    size_t differ = 0;
    for (size_t i = 0; i < image.rgba.size(); ++i) differ += image.rgba[i] != reference.rgba[i];
    EXPECT_EQ(differ, 0u) << grouped;
  }
  fs::remove_all(dir);
  fs::remove_all(xdg);
}

}  // namespace
