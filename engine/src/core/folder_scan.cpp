// SPDX-License-Identifier: MIT
// scan_folder (fx/folder_scan.h): an explicit stack of folders, only the non-throwing
// std::filesystem overloads, and each folder known by (device, inode) so that a link cycle is
// seen.
#include "fx/folder_scan.h"

#include <sys/stat.h>

#include <algorithm>
#include <set>
#include <utility>

namespace fx {

namespace fs = std::filesystem;

namespace {

std::pair<dev_t, ino_t> identity(const struct stat& st) { return {st.st_dev, st.st_ino}; }

}  // namespace

FolderScan scan_folder(const fs::path& dir, const std::vector<std::string>& extensions) {
  FolderScan scan;
  auto warn = [&](const fs::path& path, const std::string& message) {
    scan.problems.push_back({path.string(), 0, 0, "", "", message, DiagnosticKind::Io});
  };
  auto wanted = [&](const fs::path& p) {
    const std::string name = p.filename().string();
    return std::any_of(extensions.begin(), extensions.end(), [&](const std::string& ext) {
      return name.size() > ext.size() && name.compare(name.size() - ext.size(), ext.size(), ext) == 0;
    });
  };
  std::set<std::pair<dev_t, ino_t>> listed;
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) return scan;
  listed.insert(identity(st));
  std::vector<fs::path> pending{dir};
  while (!pending.empty()) {
    const fs::path folder = std::move(pending.back());
    pending.pop_back();
    std::error_code ec;
    fs::directory_iterator it(folder, ec);
    if (ec) {
      warn(folder, "cannot read this folder (" + ec.message() + "); what it holds is skipped");
      continue;
    }
    for (const fs::directory_iterator end; it != end;) {
      const fs::path path = it->path();
      // stat follows links: a link to itself or a dangling one fails here (ELOOP, ENOENT).
      if (::stat(path.c_str(), &st) != 0) {
        const std::error_code why(errno, std::generic_category());
        std::error_code is_link_ec;
        const bool link = fs::is_symlink(fs::symlink_status(path, is_link_ec));
        warn(path, std::string(link ? "a symbolic link that leads nowhere (" : "cannot read (") + why.message() +
                       "); skipped");
      } else if (S_ISDIR(st.st_mode)) {
        if (listed.insert(identity(st)).second) pending.push_back(path);
        else
          warn(path, "leads back to a folder listed already (a symbolic link loop, or a second link to it); skipped");
      } else if (S_ISREG(st.st_mode) && wanted(path)) {
        scan.files.push_back(path);
      }
      it.increment(ec);
      if (ec) {
        warn(folder, "cannot read this folder to its end (" + ec.message() + "); the rest of it is skipped");
        break;
      }
    }
  }
  std::sort(scan.files.begin(), scan.files.end());
  // The order a folder lists its entries in is the file system's: warnings in path order.
  std::stable_sort(scan.problems.begin(), scan.problems.end(),
                   [](const Diagnostic& a, const Diagnostic& b) { return a.file < b.file; });
  return scan;
}

}  // namespace fx
