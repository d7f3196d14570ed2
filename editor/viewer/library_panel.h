// SPDX-License-Identifier: MIT
#pragma once
// The Library panel (View > Library, Ctrl+L): the example graphs, the user's graphs and the node
// library as a grid of thumbnails with names, a search field, and open / add on click. What it
// lists and filters is editor/model/library_index.h; the thumbnails come from the disk cache
// (thumbnail_render.h, shared with `fxplorer thumbnails`) or are rendered off the UI thread
// (thumbnail_worker.h), the entries the grid shows first, started while the main view is idle.
// Each shows at one sample as soon as its program is compiled, then at the full samples.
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
#include "model/library_index.h"
#include "viewer/thumbnail_worker.h"

struct GLFWwindow;

namespace fx::viewer {

// What a click chose: a graph to open (through the viewer's open path) or a node type to add.
struct LibraryChoice {
  std::filesystem::path open;
  std::string add_node;
};

class LibraryPanel {
 public:
  static constexpr int kCacheReadsPerFrame = 4;  // cached PNGs read and uploaded per UI frame at most

  // `share`: the viewer's window, whose context the thumbnail worker's shares (see ThumbnailWorker).
  explicit LibraryPanel(GLFWwindow* share);
  ~LibraryPanel();
  LibraryPanel(const LibraryPanel&) = delete;
  LibraryPanel& operator=(const LibraryPanel&) = delete;

  // The window's contents (between Begin and End); lists the entries on first use. `recent` is
  // the viewer's recent files (My graphs lists them with the user graphs folder).
  std::optional<LibraryChoice> draw(const NodeLibrary& library, const std::vector<std::string>& recent,
                                    const std::filesystem::path& examples_dir, bool appearing);
  // Once per UI frame while the panel is shown: uploads what the worker finished; when `idle`,
  // reads a few cached thumbnails of the entries shown and hands the first missing one to the
  // worker once it is free. A GL context must be current; leaves the bound framebuffer and the
  // viewport as they were.
  void update(const NodeLibrary& library, bool idle);
  // The node files were reloaded: the entries are listed again (their keys may differ).
  void library_changed() { listed_ = false; }
  int thumbnails() const { return static_cast<int>(textures_.size()); }
  std::string report() const;  // what the worker rendered, for the viewer's exit summary

 private:
  void list(const NodeLibrary& library, const std::vector<std::string>& recent,
            const std::filesystem::path& examples_dir);
  void list_mine(const NodeLibrary& library, const std::vector<std::string>& recent);
  void start(const editor::LibraryEntry& entry, const NodeLibrary& library);
  void receive(ThumbnailWorker::Result result);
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

  std::unique_ptr<ThumbnailWorker> worker_;
  std::map<std::string, GLuint> textures_;     // by thumbnail key
  std::map<std::string, std::string> failed_;  // key -> why (shown as a tooltip)
  std::set<std::string> not_cached_;           // looked for on disk and missing
};

}  // namespace fx::viewer
