// SPDX-License-Identifier: MIT
#pragma once
// The Open / Save As browser's listing, without a window: a folder's subfolders and the files the
// viewer opens (graphs .json, renders .png carrying a graph, Mandelbulber2 scenes .fract to
// import), folders first, names sorted.
#include <filesystem>
#include <string>
#include <vector>

namespace fx::editor {

struct ListingEntry {
  std::string name;
  bool folder = false;
};

struct Listing {
  std::filesystem::path folder;  // absolute, normalised
  std::vector<ListingEntry> entries;
  std::string error;  // the folder cannot be read (the entries are then empty)
};

// Hidden entries (a leading '.') are left out.
Listing list_folder(const std::filesystem::path& folder,
                    const std::vector<std::string>& extensions = {".json", ".png", ".fract"});

}  // namespace fx::editor
