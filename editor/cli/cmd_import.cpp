// SPDX-License-Identifier: MIT
// fxplorer import: a Mandelbulber2 scene (.fract) as a graph file (fx/fract_import.h). The graph
// is checked as any graph file is before it is written, atomically; what the scene sets that the
// graph does not carry is counted on stdout, and listed with --report.
#include <iostream>

#include "commands.h"
#include "fx/fract_import.h"
#include "fx/graph_io.h"
#include "fx/graph_validation.h"

namespace fx::cli {

namespace {
struct ImportOptions {
  std::string input, output;
  bool report = false;
  bool still = false;  // --still: no tracks from [keyframes] / [frames]
};
}  // namespace

void register_import(CLI::App& app, const GlobalOptions& global, CommandBody& run) {
  auto options = std::make_shared<ImportOptions>();
  CLI::App* cmd = app.add_subcommand("import", "Turn a Mandelbulber2 scene (.fract) into a graph file");
  cmd->add_option("scene", options->input, "Mandelbulber2 settings file")->required()->type_name("SCENE.fract");
  cmd->add_option("-o,--output", options->output, "Graph file to write")->required()->type_name("GRAPH.json");
  cmd->add_flag("--report", options->report, "List every setting of the scene the graph does not carry");
  cmd->add_flag("--still", options->still,
                "Leave the scene's keyframes out: the still, as Mandelbulber2 renders the file");
  cmd->callback([&run, &global, options] {
    run = [&global, options] {
      NodeLibrary library = load_node_library(global);
      check_output_writable(options->output);
      const FractImport imported =
          import_fract(load_fract_file(options->input), library, {.animation = !options->still});
      if (auto problems = validate_graph(imported.graph, library, options->output); !problems.empty())
        throw InputError(problems);
      save_graph_file(imported.graph, options->output);
      std::cout << options->input << ": " << imported.formula << " -> " << options->output << " ("
                << imported.report.size() << " settings not mapped"
                << (options->report ? ")" : "; --report lists them)") << "\n";
      if (options->report)
        for (const std::string& line : imported.report) std::cout << "  " << line << "\n";
      return kExitOk;
    };
  });
}

}  // namespace fx::cli
