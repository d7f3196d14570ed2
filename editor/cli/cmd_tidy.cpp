// SPDX-License-Identifier: MIT
// fxplorer tidy: rewrite graph files with the editor's layered layout (Edit > Tidy layout). Only
// the "position" arrays change, in place in the file's own text (hand-written files keep their
// formatting, so diffs show just the moves); the result is checked by loading it again, and the
// file is replaced atomically.
#include <array>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "commands.h"
#include "fx/graph_io.h"
#include "model/auto_layout.h"

namespace fx::cli {

namespace {
// The file's text with each node's "position" value replaced; "" if the text is not shaped as
// expected (then the canonical saver writes the file instead).
std::string with_positions(std::string text, const std::map<std::string, std::array<double, 2>>& layout) {
  for (const auto& [id, p] : layout) {
    const std::string key = "\"id\": \"" + id + "\"";
    size_t at = text.find(key);
    if (at == std::string::npos || text.find(key, at + 1) != std::string::npos) return {};
    size_t pos = text.find("\"position\"", at);
    size_t open = pos == std::string::npos ? pos : text.find('[', pos);
    size_t close = open == std::string::npos ? open : text.find(']', open);
    if (close == std::string::npos || text.find('}', at) < pos) return {};
    std::ostringstream value;
    value << "[" << p[0] << ", " << p[1] << "]";
    text.replace(open, close - open + 1, value.str());
  }
  return text;
}

struct TidyOptions {
  std::vector<std::string> files;
  bool check = false;
};
}  // namespace

void register_tidy(CLI::App& app, const GlobalOptions& global, CommandBody& run) {
  auto options = std::make_shared<TidyOptions>();
  CLI::App* cmd = app.add_subcommand("tidy", "Lay out graph files' nodes in layers (as Edit > Tidy layout), in place");
  cmd->add_option("graphs", options->files, "Graph files")->required()->type_name("GRAPH.json");
  cmd->add_flag("--check", options->check, "Change nothing; exit 1 if a file is not tidy");
  cmd->callback([&run, &global, options] {
    run = [&global, options] {
      NodeLibrary library = load_node_library(global);
      // Load every file first: a bad one (exit 2) leaves all of them as they were.
      std::vector<Graph> graphs;
      std::vector<std::string> texts;
      for (const auto& file : options->files) {
        graphs.push_back(load_graph_file(file, library));
        if (!options->check) check_output_writable(file);  // a read-only file or folder: exit 2, nothing written
        std::ifstream in(file);
        std::stringstream s;
        s << in.rdbuf();
        texts.push_back(s.str());
      }
      int untidy = 0;
      for (size_t i = 0; i < graphs.size(); ++i) {
        Graph& g = graphs[i];
        const auto layout = editor::tidy_layout(g, library);
        bool changed = false;
        for (auto& n : g.nodes)
          if (auto it = layout.find(n.id); it != layout.end() && it->second != n.position)
            n.position = it->second, changed = true;
        if (!changed) continue;
        ++untidy;
        const std::string& file = options->files[i];
        if (options->check) {
          std::cout << file << ": not tidy\n";
          continue;
        }
        std::string text = with_positions(texts[i], layout);
        bool same = false;
        try {
          same = !text.empty() && serialize_graph(parse_graph(text, file, library)) == serialize_graph(g);
        } catch (const InputError&) {
          same = false;  // the text edit went wrong: fall back to the saver
        }
        if (same) write_file_atomically(file, text);
        else save_graph_file(g, file);
        std::cout << file << ": tidied" << (same ? "" : " (rewritten in the canonical format)") << "\n";
      }
      return options->check && untidy > 0 ? kExitFailure : kExitOk;
    };
  });
}

}  // namespace fx::cli
