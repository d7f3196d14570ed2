// SPDX-License-Identifier: MIT
#pragma once
// Runs `fxplorer view` as a user would, in a real window under Xvfb, for the replayed-input tests:
// in its own folder, with its XDG folders (config: recent files; state: recovery files; data: the
// user's graphs and node folder) under `xdg` instead of the user's home.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fx::test {

inline std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `fxplorer view ARGS` in `dir` on a `screen` (WxHxD) Xvfb; returns the exit code, stderr in `log`.
inline int run_view_in(const std::filesystem::path& dir, const std::filesystem::path& xdg, const std::string& args,
                       std::string& log, const std::string& screen = "1920x1080x24") {
  const std::string cmd = "cd '" + dir.string() + "' && env -u FXPLORER_NODES XDG_CONFIG_HOME='" +
                          (xdg / "config").string() + "' XDG_STATE_HOME='" + (xdg / "state").string() +
                          "' XDG_DATA_HOME='" + (xdg / "data").string() + "' timeout 240 xvfb-run -a -s '-screen 0 " +
                          screen + "' '" FX_BINARY "' view " + args + " > stdout.txt 2> stderr.txt";
  const int rc = std::system(cmd.c_str());
  log = file_text(dir / "stderr.txt");
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace fx::test
