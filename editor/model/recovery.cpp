// SPDX-License-Identifier: MIT
// Recovery files: one JSON object per process {format, document, pid, saved_at, graph}.
#include "model/recovery.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fx/graph_io.h"

namespace fx::editor {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "fxplorer-recovery";

bool process_alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

}  // namespace

fs::path recovery_dir() {
  if (const char* x = std::getenv("XDG_STATE_HOME"); x && *x) return fs::path(x) / "fxplorer" / "recovery";
  if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / ".local" / "state" / "fxplorer" / "recovery";
  return {};
}

RecoveryFile::RecoveryFile(fs::path dir)
    : dir_(std::move(dir)), path_(dir_ / ("recovery-" + std::to_string(::getpid()) + ".json")) {}

void RecoveryFile::write(const fs::path& document, const std::string& graph_text) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  nlohmann::json j;
  j["format"] = kFormat;
  j["document"] = document.empty() ? std::string() : fs::absolute(document).lexically_normal().string();
  j["pid"] = static_cast<long>(::getpid());
  j["saved_at"] = static_cast<long long>(std::time(nullptr));
  j["graph"] = graph_text;
  write_file_atomically(path_, j.dump(1) + "\n");
  written_ = true;
}

void RecoveryFile::remove() {
  std::error_code ec;
  fs::remove(path_, ec);
  written_ = false;
}

std::vector<Recovery> orphaned_recoveries(const fs::path& dir) {
  std::vector<Recovery> out;
  std::error_code ec;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const fs::path& p = it->path();
    if (p.extension() != ".json" || p.filename().string().rfind("recovery-", 0) != 0) continue;
    std::error_code size_ec;
    if (fs::file_size(p, size_ec) > 2 * kMaxGraphFileBytes || size_ec) continue;
    std::ifstream in(p, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    const auto j = nlohmann::json::parse(text.str(), nullptr, false);
    if (!j.is_object() || j.value("format", "") != kFormat || !j.contains("graph") || !j["graph"].is_string() ||
        !j.contains("pid") || !j["pid"].is_number_integer())
      continue;
    Recovery r;
    r.file = p;
    r.pid = j["pid"].get<long>();
    if (r.pid == ::getpid() || process_alive(r.pid)) continue;  // still someone's live autosave
    r.document = j.contains("document") && j["document"].is_string() ? j["document"].get<std::string>() : "";
    r.saved_at = j.contains("saved_at") && j["saved_at"].is_number_integer()
                     ? static_cast<std::time_t>(j["saved_at"].get<long long>())
                     : 0;
    r.graph_text = j["graph"].get<std::string>();
    out.push_back(std::move(r));
  }
  std::sort(out.begin(), out.end(), [](const Recovery& a, const Recovery& b) { return a.saved_at > b.saved_at; });
  return out;
}

int remove_dead_temporaries(const fs::path& dir) {
  int removed = 0;
  std::vector<fs::path> dead;
  std::error_code ec;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(".recovery-", 0) != 0) continue;
    const size_t tmp = name.rfind(".tmp");
    const size_t dash = tmp == std::string::npos ? tmp : name.find('-', tmp);
    if (dash == std::string::npos) continue;
    const std::string digits = name.substr(tmp + 4, dash - tmp - 4);
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::stol(digits);
    if (pid != ::getpid() && !process_alive(pid)) dead.push_back(it->path());
  }
  for (const fs::path& p : dead) removed += fs::remove(p, ec) ? 1 : 0;
  return removed;
}

std::string describe_time(std::time_t t) {
  std::tm local{};
  localtime_r(&t, &local);
  char buf[64];
  std::strftime(buf, sizeof buf, "%H:%M on %Y-%m-%d", &local);
  return buf;
}

}  // namespace fx::editor
