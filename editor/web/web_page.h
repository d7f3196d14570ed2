// SPDX-License-Identifier: MIT
#pragma once
// The self-contained web page of `fxplorer export` (editor/cli/cmd_export.cpp, docs/web-export.md):
// the embedded template and the graph block that `fxplorer extract page.html` reads back.
#include <optional>
#include <string>
#include <string_view>

namespace fx {

// editor/web/page_template.html, embedded at build time (cmake/embed_file.cmake).
std::string_view web_page_template();

namespace cli {

// JSON text made safe inside a <script> element: "</" and "<!--" cannot end or change the
// element. Reversible for JSON that nlohmann writes, which never contains the escapes it uses.
std::string script_safe_json(std::string_view json);
// The graph an exported page carries, as the exporter wrote it; nullopt when it carries none.
std::optional<std::string> graph_from_page(std::string_view html);
// The same read from a file (bad input, exit 2, if it cannot be read).
std::optional<std::string> graph_from_page_file(const std::string& path);
// A path ending in .html or .htm (any case).
bool looks_like_html_file(const std::string& path);

}  // namespace cli
}  // namespace fx
