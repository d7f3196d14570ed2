// SPDX-License-Identifier: MIT
// fxplorer compile: write the generated shader of a graph for one of the codegen's targets.
#include <iostream>

#include "baked_bound.h"
#include "commands.h"
#include "fx/codegen.h"
#include "fx/glsl_validator.h"
#include "fx/graph_io.h"

namespace fx::cli {

namespace {
struct CompileOptions {
  std::string file;
  std::string output = "-";
  std::string target = "glsl";
  bool bake = false;
  bool print_params = false;
  bool no_probe = false;  // --no-probe-bound
};
}  // namespace

void register_compile(CLI::App& app, const GlobalOptions& global, CommandBody& run) {
  auto options = std::make_shared<CompileOptions>();
  CLI::App* cmd =
      app.add_subcommand("compile", "Generate the GLSL fragment shader of a graph (validated before it is written)");
  cmd->add_option("graph", options->file, "Graph file")->required()->type_name("GRAPH.json");
  cmd->add_option("-o,--output", options->output, "Output file, or - for stdout")->type_name("OUT.frag");
  std::string targets_help;  // from the codegen's table of targets (fx/codegen_targets.h)
  std::vector<std::string> target_choices;
  for (const TargetInfo& t : codegen_targets()) {
    targets_help += (targets_help.empty() ? "" : "; ") + std::string(t.name) + ": " + std::string(t.summary);
    target_choices.emplace_back(t.name);
  }
  cmd->add_option("--target", options->target, targets_help)->check(CLI::IsMember(target_choices));
  cmd->add_flag("--bake", options->bake, "Turn params into constants (final renders, export)");
  cmd->add_flag("--params", options->print_params,
                "Print the parameter table (uniform, node, param, value) and where the bound comes from to stderr");
  cmd->add_flag(
      "--no-probe-bound", options->no_probe,
      "Baking targets: leave a scene whose nodes declare no bound unbounded (no probe of the field on the GPU)");
  cmd->callback([&run, &global, options] {
    run = [&global, options] {
      NodeLibrary library = load_node_library(global);
      Graph graph = load_graph_file(options->file, library);
      const Target target = find_target(options->target)->target;  // CLI11 checked the name
      // A baked camera and scene: the probed bound holds (fx/bound_probe.h). Not for glsl-baked,
      // whose camera is a uniform that may leave the reach the probe covered.
      const bool bakes = target == Target::Shadertoy || (target == Target::Glsl && options->bake);
      std::string bound_line;
      const Graph baked =
          bakes ? naming_file(
                      options->file,
                      [&] { return graph_to_bake(graph, library, options->file, !options->no_probe, &bound_line); })
                : graph;
      GeneratedShader shader = naming_file(options->file, [&] {
        return generate_shader(baked, library, {target, options->bake});
      });
      ValidationResult result = validate_generated(shader);
      if (!result.ok) throw InputError(shader_error_diagnostics(shader, result, options->file));
      if (options->print_params && !bound_line.empty()) std::cerr << bound_line << '\n';
      if (options->print_params)
        for (const auto& p : shader.params) {
          std::cerr << p.uniform << "  " << p.node_id << "." << p.param << " =";
          for (double c : p.value) std::cerr << ' ' << c;
          std::cerr << '\n';
        }
      if (options->output == "-") {
        std::cout << shader.source;
      } else {
        write_output(options->output, shader.source);
      }
      return kExitOk;
    };
  });
}

}  // namespace fx::cli
