// SPDX-License-Identifier: MIT
// fxplorer check: load, generate and validate graphs without rendering (CI, pre-commit hooks).
#include <iostream>

#include "commands.h"
#include "fx/codegen.h"
#include "fx/codegen_targets.h"
#include "fx/glsl_validator.h"
#include "fx/graph_io.h"

namespace fx::cli {

namespace {

struct CheckOptions {
  std::vector<std::string> files;
  bool quiet = false;
};

// Checks one graph for every exported target; returns the problems found (`omitted` counts those left out).
std::vector<Diagnostic> check_graph(const std::string& file, const NodeLibrary& library, int& node_count,
                                    size_t& omitted) {
  std::vector<Diagnostic> problems;
  try {
    Graph graph = load_graph_file(file, library);
    for (const TargetInfo& t : codegen_targets()) {
      if (!t.exported) continue;  // the field and probe targets reuse the renderer's scene code
      GeneratedShader shader = generate_shader(graph, library, {t.target, false});
      node_count = shader.node_count;
      auto errors =
          shader_error_diagnostics(shader, validate_generated(shader), file, "[" + std::string(t.name) + "] ");
      problems.insert(problems.end(), errors.begin(), errors.end());
    }
  } catch (const InputError& e) {
    omitted = e.omitted();
    auto named = with_file(e.diagnostics(), file);
    problems.insert(problems.end(), named.begin(), named.end());
  }
  return problems;
}

}  // namespace

void register_check(CLI::App& app, const GlobalOptions& global, CommandBody& run) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* cmd = app.add_subcommand(
      "check", "Parse, type-check, generate and validate graphs with glslang (every exported target)");
  cmd->add_option("graphs", options->files, "Graph files")->required()->type_name("GRAPH.json");
  cmd->add_flag("-q,--quiet", options->quiet, "Print only problems");
  cmd->callback([&run, &global, options] {
    run = [&global, options] {
      std::vector<Diagnostic> library_problems;
      NodeLibrary library = load_node_library(global, &library_problems);
      bool all_ok = library_problems.empty();
      for (const auto& file : options->files) {
        int nodes = 0;
        size_t omitted = 0;
        auto problems = check_graph(file, library, nodes, omitted);
        if (problems.empty()) {
          if (!options->quiet)
            std::cout << file << ": ok (" << nodes << " nodes; " << target_names(true) << " valid)\n";
        } else {
          all_ok = false;
          print_diagnostics(problems, omitted);
        }
      }
      return all_ok ? kExitOk : kExitBadInput;
    };
  });
}

}  // namespace fx::cli
