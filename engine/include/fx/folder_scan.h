// SPDX-License-Identifier: MIT
#pragma once
// Listing the files of a folder tree that someone else filled (node folders, the per-user node
// folder every command loads, the Library panel's graph folders): it never throws, and a part it
// cannot read is one warning naming that path while the rest is still listed.
#include <filesystem>
#include <string>
#include <vector>

#include "fx/diagnostics.h"

namespace fx {

struct FolderScan {
  std::vector<std::filesystem::path> files;  // sorted by path
  // One per entry skipped (kind Io, the path as file): a folder that cannot be opened or read
  // to its end, an entry whose type cannot be read (a link to itself, a dangling link, no
  // permission), a link back to a folder already being listed (a loop).
  std::vector<Diagnostic> problems;
};

// Every regular file under `dir` whose name ends with one of `extensions` (".glsl"), recursively.
// Symbolic links are followed, to files and to folders, but a folder is listed once: a link that
// leads back to a folder on the way (or one listed already) is a warning, not a loop. A missing
// `dir` lists nothing and warns nothing (the caller decides whether that is a problem).
FolderScan scan_folder(const std::filesystem::path& dir, const std::vector<std::string>& extensions);

}  // namespace fx
