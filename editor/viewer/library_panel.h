// SPDX-License-Identifier: MIT
#pragma once
// The Library panel (View > Library, Ctrl+L): the example graphs, the user's graphs and the node
// library as a grid of thumbnails with names, a search field, and open / add on click. What it
// lists and filters is editor/model/library_index.h; the thumbnails come from the disk cache
// (thumbnail_render.h, shared with `fxplorer thumbnails`) or are rendered by a renderer of its
// own a step per UI frame while the main view is idle, as the node previews are.
#include <epoxy/gl.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "fx/node_library.h"
#include "fx/renderer.h"
#include "model/library_index.h"

namespace fx::viewer {

// What a click chose: a graph to open (through the viewer's open path) or a node type to add.
struct LibraryChoice {
  std::filesystem::path open;
  std::string add_node;
};

class LibraryPanel {
 public:
  static constexpr double kStepBudget = 0.004;   // seconds of thumbnail rendering per UI frame at most
  static constexpr int kCacheReadsPerFrame = 4;  // cached PNGs read and uploaded per UI frame at most

  LibraryPanel();
  ~LibraryPanel();
  LibraryPanel(const LibraryPanel&) = delete;
  LibraryPanel& operator=(const LibraryPanel&) = delete;

  // The window's contents (between Begin and End); lists the entries on first use. `recent` is
  // the viewer's recent files (My graphs lists them with the user graphs folder).
  std::optional<LibraryChoice> draw(const NodeLibrary& library, const std::vector<std::string>& recent,
                                    const std::filesystem::path& examples_dir, bool appearing);
  // Once per UI frame while the panel is shown: when `idle`, reads a few cached thumbnails of the
  // entries shown and advances the render of one missing one. A GL context must be current;
  // leaves the bound framebuffer and the viewport as they were.
  void update(const NodeLibrary& library, bool idle);
  // The node files were reloaded: the entries are listed again (their keys may differ).
  void library_changed() { listed_ = false; }
  int thumbnails() const { return static_cast<int>(textures_.size()); }

 private:
  void list(const NodeLibrary& library, const std::vector<std::string>& recent,
            const std::filesystem::path& examples_dir);
  void list_mine(const NodeLibrary& library, const std::vector<std::string>& recent);
  void start(const editor::LibraryEntry& entry, const NodeLibrary& library);
  void finish();
  void fail(const std::string& key, const std::string& why);
  GLuint upload(const Image& image);

  std::vector<editor::LibraryEntry> entries_;
  std::vector<std::string> listed_recent_;
  bool listed_ = false;
  editor::LibrarySection section_ = editor::LibrarySection::Examples;
  char search_[128] = "";
  static constexpr int kFocusFrames = 4;  // frames the search keeps asking for the keyboard after opening
  int focus_frames_ = 0;
  bool search_active_ = false, deselect_ = false;
  std::vector<size_t> shown_;  // the entries the grid shows this frame, in order
  std::filesystem::path cache_dir_;

  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<RenderJob> job_;
  std::string job_key_, job_graph_json_;
  std::map<std::string, GLuint> textures_;     // by thumbnail key
  std::map<std::string, std::string> failed_;  // key -> why (shown as a tooltip)
  std::set<std::string> not_cached_;           // looked for on disk and missing
};

}  // namespace fx::viewer
