// SPDX-License-Identifier: MIT
// fxplorer extract: the graph a render or a page carries, byte for byte once it reads as a graph
// (a file someone sent may carry anything: fx/extracted_graph.h).
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "fx/extracted_graph.h"
#include "fx/graph_io.h"
#include "fx/image_io.h"
#include "web/web_page.h"

namespace fx::cli {
namespace {

struct ExtractOptions {
  std::string image;
  std::string output = "-";
};

int extract_command(const ExtractOptions& o) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(o.image, ec)) bad_input(o.image, "no such file", DiagnosticKind::Io);
  std::optional<std::string> graph;
  if (looks_like_html_file(o.image)) {  // a page of fxplorer export (editor/web/web_page.h)
    graph = graph_from_page_file(o.image);
    if (!graph) bad_input(o.image, "the page carries no fxplorer graph (only pages of fxplorer export do)");
  } else {
    if (!looks_like_image_file(o.image))
      bad_input(o.image, "not a PNG or EXR image or an exported page (only those carry a graph)");
    try {
      graph = read_embedded_graph(o.image);
    } catch (const std::exception& e) {
      // The image reader's messages already start with the path; say it once.
      std::string message = e.what();
      if (message.starts_with(o.image + ": ")) message.erase(0, o.image.size() + 2);
      bad_input(o.image, message);
    }
  }
  if (!graph) bad_input(o.image, "the image carries no fxplorer graph");
  // Not JSON, nested past the reader's limit, not a graph: exit 2 here rather than hand it on.
  // The text written holds no control character a terminal would act on.
  const std::string text = checked_extracted_graph(*graph, o.image);
  if (o.output == "-") {
    std::cout << text;
  } else {
    write_output(o.output, text);
  }
  return kExitOk;
}

}  // namespace

void register_extract(CLI::App& app, const GlobalOptions& /*global*/, CommandBody& run) {
  auto options = std::make_shared<ExtractOptions>();
  CLI::App* cmd = app.add_subcommand("extract", kExtractAbout);
  cmd->add_option("image", options->image, "A render made by fxplorer, or a page of fxplorer export")
      ->required()
      ->type_name("IMAGE.png");
  cmd->add_option("-o,--output", options->output, "Graph file to write, or - for stdout")->type_name("GRAPH.json");
  cmd->callback([&run, options] { run = [options] { return extract_command(*options); }; });
}

}  // namespace fx::cli
