// fxplorer compile: write the generated shader (GL 4.5 core or Shadertoy) for a graph.
#include <iostream>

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
};
}  // namespace

void register_compile(CLI::App& app, const GlobalOptions& global, CommandBody& run) {
  auto options = std::make_shared<CompileOptions>();
  CLI::App* cmd = app.add_subcommand("compile", "Generate the GLSL fragment shader of a graph (validated before it is written)");
  cmd->add_option("graph", options->file, "Graph file")->required()->type_name("GRAPH.json");
  cmd->add_option("-o,--output", options->output, "Output file, or - for stdout")->type_name("OUT.frag");
  cmd->add_option("--target", options->target, "glsl: GL 4.5 core with uniforms; shadertoy: mainImage, all baked")
      ->check(CLI::IsMember({"glsl", "shadertoy"}));
  cmd->add_flag("--bake", options->bake, "Turn params into constants (final renders, export)");
  cmd->add_flag("--params", options->print_params, "Print the parameter table (uniform, node, param, value) to stderr");
  cmd->callback([&run, &global, options] {
    run = [&global, options] {
      NodeLibrary library = load_node_library(global);
      Graph graph = load_graph_file(options->file, library);
      const bool shadertoy = options->target == "shadertoy";
      GeneratedShader shader = naming_file(options->file, [&] {
        return generate_shader(graph, library, {shadertoy ? Target::Shadertoy : Target::Glsl, options->bake});
      });
      ValidationResult result =
          validate_generated(shader, shadertoy ? GlslDialect::ShadertoyEs300 : GlslDialect::Desktop450);
      if (!result.ok) throw InputError(shader_error_diagnostics(shader, result, options->file));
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
