// SPDX-License-Identifier: MIT
#include "model/library_index.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "fx/codegen.h"
#include "fx/diagnostics.h"
#include "fx/folder_scan.h"
#include "fx/graph_io.h"
#include "fx/graph_validation.h"
#include "model/node_preview.h"

namespace fx::editor {
namespace fs = std::filesystem;

namespace {

fs::path xdg_dir(const char* variable, const char* fallback, const char* leaf) {
  if (const char* x = std::getenv(variable); x && *x) return fs::path(x) / "fxplorer" / leaf;
  if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / fallback / "fxplorer" / leaf;
  return {};
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

std::string size_suffix(int width, int height) {
  return "\nsize " + std::to_string(width) + "x" + std::to_string(height) + "\n" + kGeneratorVersion;
}

// What a node's file says that can change its picture, for its thumbnail key.
std::string node_definition_text(const NodeDef& def) {
  std::ostringstream out;
  out << def.name << '\n' << def.library_glsl << '\n' << def.instance_glsl << '\n' << def.bound_glsl << '\n';
  for (const ParamDef& p : def.params) {
    out << p.name << ' ';
    for (double v : value_components(p.default_value)) out << v << ',';
    for (const std::string& o : p.options) out << o << '|';
    out << '\n';
  }
  out << def.group_hash;
  return out.str();
}

LibraryEntry graph_entry(const fs::path& path, const fs::path& root, LibrarySection section, const NodeLibrary& library,
                         int width, int height) {
  LibraryEntry e;
  e.section = section;
  e.name = path.stem().string();
  e.path = path;
  if (!root.empty()) {
    const fs::path folder = path.lexically_relative(root).parent_path();
    e.category = folder.string();
  }
  try {
    Graph g = load_graph_file(path, library);
    e.doc = g.title;
    e.key = graph_thumbnail_key(g, width, height);
    e.graph = std::move(g);
  } catch (const InputError& err) {
    const auto& d = err.diagnostics();
    e.error = d.empty() ? path.string() + ": does not load" : d.front().to_string();
  } catch (const std::exception& err) {
    e.error = path.string() + ": " + err.what();
  }
  return e;
}

}  // namespace

fs::path thumbnail_cache_dir() { return xdg_dir("XDG_CACHE_HOME", ".cache", "thumbnails"); }
fs::path user_graphs_dir() { return xdg_dir("XDG_DATA_HOME", ".local/share", "graphs"); }

fs::path find_examples_dir(const fs::path& executable_dir) {
  fs::path dir = executable_dir;
  for (int up = 0; up < 5 && !dir.empty(); ++up, dir = dir.parent_path()) {
    std::error_code ec;
    if (fs::is_directory(dir / "graphs" / "examples", ec)) return dir / "graphs";  // a build in a clone
    // An installed prefix: <prefix>/bin/fxplorer and <prefix>/libexec/fxplorer/fxplorer-gl
    // both reach <prefix>/share/fxplorer (cmake --install, the .deb).
    if (fs::is_directory(dir / "share" / "fxplorer" / "graphs" / "examples", ec))
      return dir / "share" / "fxplorer" / "graphs";
    if (dir == dir.parent_path()) break;
  }
  return {};
}

std::string content_hash(std::string_view bytes) {
  std::uint64_t a = 1469598103934665603ull, b = 0x84222325cbf29ce4ull;
  for (unsigned char c : bytes) {
    a = (a ^ c) * 1099511628211ull;
    b = (b ^ c) * 0x100000001b3ull ^ (b >> 29);
  }
  char text[33];
  std::snprintf(text, sizeof text, "%016llx%016llx", static_cast<unsigned long long>(a),
                static_cast<unsigned long long>(b));
  return text;
}

std::string graph_thumbnail_key(const Graph& graph, int width, int height) {
  return content_hash("graph\n" + serialize_graph(graph) + size_suffix(width, height));
}

std::string node_thumbnail_key(const Graph& preview, const NodeDef& def, int width, int height) {
  return content_hash("node\n" + serialize_graph(preview) + "\n" + node_definition_text(def) +
                      size_suffix(width, height));
}

fs::path thumbnail_path(const fs::path& cache_dir, const std::string& key) { return cache_dir / (key + ".png"); }

bool png_header_matches(std::string_view bytes, int width, int height) {
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  // signature, IHDR length (13), "IHDR", width, height (big-endian): 24 bytes.
  if (bytes.size() < 24) return false;
  for (int i = 0; i < 8; ++i)
    if (static_cast<unsigned char>(bytes[i]) != kSignature[i]) return false;
  if (bytes.substr(12, 4) != "IHDR") return false;
  auto be32 = [&](size_t at) {
    std::uint32_t v = 0;
    for (size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return be32(8) == 13 && be32(16) == static_cast<std::uint32_t>(width) &&
         be32(20) == static_cast<std::uint32_t>(height);
}

std::vector<LibraryEntry> list_graph_entries(const fs::path& dir, LibrarySection section, const NodeLibrary& library,
                                             int width, int height, std::vector<Diagnostic>* skipped) {
  // A folder it cannot read, a link to itself or a link loop is skipped with a warning and
  // the rest is still listed (fx/folder_scan.h).
  FolderScan scan = scan_folder(dir, {".json"});
  if (skipped) skipped->insert(skipped->end(), scan.problems.begin(), scan.problems.end());
  std::vector<LibraryEntry> entries;
  for (const fs::path& p : scan.files)
    if (p.filename().string().find(".schema.") == std::string::npos)
      entries.push_back(graph_entry(p, dir, section, library, width, height));
  return entries;
}

std::vector<LibraryEntry> list_recent_entries(const std::vector<std::string>& recent, const fs::path& except,
                                              const NodeLibrary& library, int width, int height) {
  std::vector<LibraryEntry> entries;
  for (const std::string& r : recent) {
    const fs::path p(r);
    std::error_code ec;
    if (p.extension() != ".json" || !fs::is_regular_file(p, ec)) continue;
    if (!except.empty() && !p.lexically_relative(except).empty() && *p.lexically_relative(except).begin() != "..")
      continue;
    entries.push_back(graph_entry(p, {}, LibrarySection::MyGraphs, library, width, height));
    entries.back().category = "recent";
  }
  return entries;
}

std::vector<LibraryEntry> list_node_entries(const NodeLibrary& library, int width, int height) {
  std::vector<LibraryEntry> entries;
  for (const NodeDef* def : library.all()) {
    // A node that needs an input of its own has nothing to show alone (a union, a transform).
    if (std::any_of(def->inputs.begin(), def->inputs.end(), [](const PortDef& p) { return !p.optional; })) continue;
    Graph alone;
    alone.nodes.push_back({def->name, def->name, {}, {0.0, 0.0}});
    std::optional<NodePreview> preview = build_node_preview(alone, library, def->name);
    if (!preview || !validate_graph(preview->graph, library).empty()) continue;
    LibraryEntry e;
    e.section = LibrarySection::Nodes;
    e.name = def->name;
    e.node_type = def->name;
    e.category = def->category;
    e.doc = def->doc;
    e.key = node_thumbnail_key(preview->graph, *def, width, height);
    e.graph = std::move(preview->graph);
    entries.push_back(std::move(e));
  }
  return entries;
}

bool entry_matches(const LibraryEntry& entry, std::string_view query) {
  const std::string haystack = lower(entry.name + "\n" + entry.doc + "\n" + entry.category);
  std::istringstream words{lower(query)};
  for (std::string word; words >> word;)
    if (haystack.find(word) == std::string::npos) return false;
  return true;
}

std::vector<size_t> filter_entries(const std::vector<LibraryEntry>& entries, std::string_view query) {
  std::vector<size_t> shown;
  for (size_t i = 0; i < entries.size(); ++i)
    if (entry_matches(entries[i], query)) shown.push_back(i);
  return shown;
}

}  // namespace fx::editor
