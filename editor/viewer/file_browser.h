// SPDX-License-Identifier: MIT
#pragma once
// The Open / Save As file browser: an ImGui list of the folders and .json/.png files in the
// folder of the path being edited (editor/model/file_listing.h does the listing).
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <string>

#include "model/file_listing.h"

namespace fx::viewer {

class FileBrowser {
 public:
  // Draws the listing for the folder of `path` (the popup's path field): a click on a folder enters
  // it, a click on a file puts its path in the field. True on a double-click on a file: take it now.
  bool draw(char* path, size_t size);

 private:
  editor::Listing listing_;
  std::string listed_;  // the folder listing_ is of
  std::chrono::steady_clock::time_point listed_at_{};
};

}  // namespace fx::viewer
