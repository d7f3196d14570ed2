// SPDX-License-Identifier: MIT
// The new-graph template and the shipped-graph test (new_graph.h).
#include "model/new_graph.h"

#include <algorithm>
#include <map>
#include <string>

namespace fx::editor {

namespace fs = std::filesystem;

Graph new_graph_template() {
  Graph g;
  g.title = "Untitled";
  g.author = "";
  g.output = "render";
  auto node = [&](std::string id, std::string type, double x, double y, std::map<std::string, Value> params) {
    Node n;
    n.id = std::move(id);
    n.type = std::move(type);
    n.position = {x, y};
    n.params = std::move(params);
    g.nodes.push_back(std::move(n));
  };
  node("shape", "sphere", 120, 220, {});
  node("light", "phong", 120, 274, {{"position", std::vector<double>{10.0, 10.0, -10.0}}});
  node("sky", "background_gradient", 120, 345, {});
  node("render", "render", 400, 220,
       {{"camera_position", std::vector<double>{3.6, 2.2, -3.6}},
        {"camera_target", std::vector<double>{0.0, 0.0, 0.0}}});
  g.links = {{{"shape", "out"}, {"render", "scene"}},
             {{"light", "out"}, {"render", "light"}},
             {{"sky", "out"}, {"render", "background"}}};
  return g;
}

bool is_shipped_graph(const fs::path& path, const fs::path& examples_dir) {
  if (path.empty() || examples_dir.empty()) return false;
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) return false;
  const fs::path root = fs::weakly_canonical(fs::absolute(examples_dir, ec), ec);
  if (ec) return false;
  const auto [end, ignored] = std::mismatch(root.begin(), root.end(), file.begin(), file.end());
  return end == root.end();
}

fs::path suggested_save_path(const fs::path& source, const fs::path& user_dir) {
  const fs::path name = source.empty() ? fs::path("untitled.json") : source.filename();
  return user_dir.empty() ? name : user_dir / name;
}

}  // namespace fx::editor
