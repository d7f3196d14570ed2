// SPDX-License-Identifier: MIT
// fxplorer: the command-line entry point. Subcommands live in cmd_<name>.cpp; this file wires
// them up and maps failures to exit codes (0 ok, 1 failure while working, 2 bad input).
#include <iostream>
#include <new>
#include <nlohmann/json.hpp>

#include "cli_docs.h"
#include "commands.h"
#include "fx/codegen.h"
#include "fx/diagnostics.h"

int main(int argc, char** argv) {
  using namespace fx::cli;
#ifndef FX_CLI_GL
  run_gl_command_if_named(argc, argv);  // render, extract, view, mesh, video: fxplorer-gl (gl_forward.cpp)
#endif
  CLI::App app{
      "fxplorer: a node-graph fractal composer. Graphs of fractal, fold, shading and effect nodes\n"
      "become one GLSL fragment shader, rendered by sphere tracing."};
  app.set_version_flag("--version", version_line());
  app.require_subcommand(1);
  app.fallthrough();
  GlobalOptions global;
  app.add_option("--nodes", global.node_dirs, "Extra node folder (repeatable); also $FXPLORER_NODES")->type_name("DIR");

  CommandBody run;
  register_check(app, global, run);
  register_compile(app, global, run);
  register_nodes(app, global, run);
  register_render(app, global, run);
  register_extract(app, global, run);
  register_view(app, global, run);
  register_mesh(app, global, run);
  register_tidy(app, global, run);
  register_import(app, global, run);
  register_video(app, global, run);
  register_export(app, global, run);
  register_thumbnails(app, global, run);
  register_thumbnail(app, global, run);

  // --man-page and --bash-completion: the build installs what they print (cli_docs.h).
  if (print_cli_docs_if_asked(argc, argv, app, {FX_VERSION, FX_RELEASE_DATE})) return kExitOk;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  // The one exception boundary of a command. Bad input is printed as its diagnostics; anything
  // else is a failure while working, one line, never a library's raw text.
  try {
    return run ? run() : kExitBadInput;
  } catch (const fx::InputError& e) {
    print_diagnostics(e.diagnostics(), e.omitted());
    return kExitBadInput;
  } catch (const nlohmann::json::exception& e) {
    // Every reader checks its fields first, so this is a bug; say so without nlohmann's "[json.exception...]".
    std::string what = e.what();
    if (auto close = what.find("] "); what.starts_with("[json.exception") && close != std::string::npos)
      what = what.substr(close + 2);
    print_failure("unexpected JSON error (a bug; please report it): " + what);
  } catch (const std::bad_alloc&) {
    print_failure("out of memory");
  } catch (const std::exception& e) {
    print_failure(e.what());
  } catch (...) {
    print_failure("unexpected error");
  }
  return kExitFailure;
}
