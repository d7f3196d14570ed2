// SPDX-License-Identifier: MIT
// Folder listing for the file browser.
#include "model/file_listing.h"

#include <algorithm>
#include <cctype>

namespace fx::editor {

namespace fs = std::filesystem;

Listing list_folder(const fs::path& folder, const std::vector<std::string>& extensions) {
  Listing out;
  std::error_code ec;
  out.folder = fs::absolute(folder, ec).lexically_normal();
  if (!out.folder.has_filename() && out.folder.has_relative_path())
    out.folder = out.folder.parent_path();  // "a/b/.." -> "a/" -> "a"
  for (auto it = fs::directory_iterator(out.folder, fs::directory_options::skip_permission_denied, ec);
       !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code type_ec;
    if (it->is_directory(type_ec)) {
      out.entries.push_back({name, true});
      continue;
    }
    std::string ext = it->path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (std::find(extensions.begin(), extensions.end(), ext) != extensions.end()) out.entries.push_back({name, false});
  }
  if (ec) {
    out.entries.clear();
    out.error = out.folder.string() + ": " + ec.message();
  }
  std::sort(out.entries.begin(), out.entries.end(), [](const ListingEntry& a, const ListingEntry& b) {
    return a.folder != b.folder ? a.folder : a.name < b.name;
  });
  return out;
}

}  // namespace fx::editor
