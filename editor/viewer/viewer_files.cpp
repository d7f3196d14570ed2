// SPDX-License-Identifier: MIT
// The viewer's files: the recent list, the graph file and node folders watched for hot reload,
// autosave to a recovery file and the recovery offered after a crash.
#include "viewer/viewer.h"

#include <cstdlib>
#include <fstream>

#include "fx/folder_scan.h"
#include "fx/graph_io.h"
#include "fx/group.h"
#include "fx/image_io.h"

namespace fx::viewer {

fs::path config_dir() {
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x) return fs::path(x) / "fxplorer";
  if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / ".config" / "fxplorer";
  return {};
}

std::optional<fs::file_time_type> mtime(const fs::path& p) {
  std::error_code ec;
  auto t = fs::last_write_time(p, ec);
  if (ec) return std::nullopt;
  return t;
}

// A fingerprint of every node and group file in the watched folders (paths + mtimes), listed as
// the library loads them (fx/folder_scan.h: an unreadable part or a link loop is skipped; the
// library's reload warns about it).
std::string node_dirs_stamp(const std::vector<fs::path>& dirs) {
  std::string stamp;
  for (const auto& dir : dirs)
    for (const fs::path& file : scan_folder(dir, {".glsl", ".json"}).files)
      if (auto t = mtime(file)) stamp += file.string() + std::to_string(t->time_since_epoch().count()) + ";";
  return stamp;
}

void Viewer::load_recent() {
  if (fs::path dir = config_dir(); !dir.empty()) {
    std::ifstream in(dir / "recent.txt");
    for (std::string line; std::getline(in, line);)
      if (!line.empty()) recent_.push_back(line);
  }
}

void Viewer::add_recent(const fs::path& path) {
  std::string p = fs::absolute(path).lexically_normal().string();
  std::erase(recent_, p);
  recent_.insert(recent_.begin(), p);
  if (recent_.size() > 10) recent_.resize(10);
  fs::path dir = config_dir();
  if (dir.empty() || options_.frames > 0) return;  // tests leave the user's config alone
  std::error_code ec;
  fs::create_directories(dir, ec);
  std::string text;
  for (const auto& r : recent_) text += r + "\n";
  try {
    write_file_atomically(dir / "recent.txt", text);
  } catch (const std::exception&) {
  }
}

// Polled ~4 times a second: the graph file (an external edit becomes an undoable step; a broken
// or half-written file leaves everything as it is and says why) and the node folders.
void Viewer::watch_files() {
  if (seconds_since(last_poll_) < 0.25) return;
  last_poll_ = Clock::now();
  if (!watched_dirs_.empty()) {
    std::string stamp = node_dirs_stamp(watched_dirs_);
    if (!node_stamp_.empty() && stamp != node_stamp_) reload_node_library();
    node_stamp_ = stamp;
  }
  if (doc_->path().empty()) return;
  auto t = mtime(doc_->path());
  if (!t || t == graph_mtime_) return;
  graph_mtime_ = t;
  try {
    Graph g = load_graph_file(doc_->path(), library_);
    problems_.clear("reload");
    node_errors_ = problems_.by_node();
    commit_camera();
    // An external edit that leaves the file's camera alone keeps the view the user has.
    const auto in_file = editor::graph_camera(g, library_);
    const auto view = doc_->camera();
    const bool keep_view = in_file && view && in_file == file_camera_ && in_file != view;
    file_camera_ = in_file;
    if (keep_view) editor::put_camera(g, *view);
    if (serialize_graph(g) == serialize_graph(doc_->graph())) {
      if (status_is_error_) rebuild();
      return;
    }
    on_change(doc_->apply(editor::ReplaceGraph{g, "reload " + doc_->path().filename().string()}));
    if (!keep_view) doc_->mark_saved();  // the document is what the file says now
    update_title();
    if (!status_is_error_) set_status("reloaded " + doc_->path().string() + " (Ctrl+Z undoes the reload)", false);
  } catch (const InputError& e) {
    problems_.set("reload", e.diagnostics());
    node_errors_ = problems_.by_node();
    set_status("reload failed, keeping the last good graph: " +
                   (e.diagnostics().empty() ? std::string(e.what()) : e.diagnostics().front().to_string()),
               true);
  } catch (const std::exception& e) {
    set_status(std::string("reload failed: ") + e.what(), true);
  }
}

// A node file changed: the library is rebuilt aside and replaces the old one only when whole, so
// a broken node file (or a throw from its metadata) keeps the last good library and shader.
void Viewer::reload_node_library() {
  std::vector<Diagnostic> problems;
  try {
    NodeLibrary fresh;
    if (options_.source_node_dir.empty()) {
      fresh = options_.load_library();
    } else {
      fresh.add_directory(options_.source_node_dir, problems);
      for (const auto& dir : options_.user_node_dirs) fresh.add_directory(dir, problems);
      // The per-user folder "save group as node" writes to (it may not have existed at start).
      if (std::error_code ec; fs::is_directory(user_node_folder(), ec))
        fresh.add_directory(user_node_folder(), problems);
    }
    library_ = std::move(fresh);  // in place: the document holds a pointer to library_
  } catch (const InputError& e) {
    problems_.set("node files", e.diagnostics());
    node_errors_ = problems_.by_node();
    return set_status("node library reload failed, keeping the last good one: " +
                          (e.diagnostics().empty() ? std::string(e.what()) : e.diagnostics().front().to_string()),
                      true);
  } catch (const std::exception& e) {
    problems_.set("node files", {{"", 0, 0, "", "", e.what()}});
    node_errors_ = problems_.by_node();
    return set_status(std::string("node library reload failed, keeping the last good one: ") + e.what(), true);
  }
  if (previews_) previews_->library_changed();
  if (library_panel_) library_panel_->library_changed();
  problems_.set("node files", problems);
  if (!problems.empty()) set_status("node file skipped: " + problems.front().to_string(), true);
  else set_status("node library reloaded", false);
  rebuild();
}

// While the document has unsaved changes, its current state goes to this process's recovery
// file within about two seconds of an edit, written on the autosaver's thread
// (editor/model/autosaver.h: 1 s after the last edit, every 1.5 s during a run of edits, by
// default); once the document is clean again the file goes.
void Viewer::autosave() {
  if (!autosaver_) return;
  if (std::string error = autosaver_->take_error(); !error.empty()) set_status("autosave failed: " + error, true);
  autosaver_->update(doc_->revision(), doc_->dirty(), doc_->path(), doc_->graph());
  if (!doc_->dirty() && autosaver_->on_disk()) autosaver_->remove();
}

void Viewer::remove_recovery() {
  if (autosaver_) autosaver_->remove();
}

// On start: the newest recovery file a crashed viewer left is offered.
void Viewer::offer_recovery() {
  const fs::path dir = editor::recovery_dir();
  if (dir.empty()) return;
  autosaver_ = std::make_unique<editor::Autosaver>(editor::RecoveryFile(dir), options_.autosave_seconds,
                                                   1.5 * options_.autosave_seconds);
  editor::remove_dead_temporaries(dir);
  auto orphans = editor::orphaned_recoveries(dir);
  if (orphans.empty()) return;
  offered_recovery_ = std::move(orphans.front());
  want_recovery_prompt_ = true;
}

// The recovered graph replaces the document as one undoable step over the file it belongs to, so
// it is unsaved (Ctrl+S writes it there) and Ctrl+Z shows the file as it was.
void Viewer::recover(const editor::Recovery& r) {
  const std::string name = r.document.empty() ? std::string("untitled") : r.document.string();
  Graph recovered = parse_graph(r.graph_text, name + " (recovered)", library_);
  std::error_code ec;
  if (!r.document.empty() && fs::exists(r.document, ec)) {
    try {
      open_document(load_graph_file(r.document, library_), r.document);
    } catch (const InputError&) {
      open_document(recovered, r.document);  // the file itself broke since: the recovery is all there is
    }
  } else {
    open_document(recovered, r.document);
  }
  on_change(doc_->apply(editor::ReplaceGraph{std::move(recovered), "recover unsaved changes"}));
  fs::remove(r.file, ec);  // this process's own recovery file takes over a second later
  set_status("recovered the unsaved changes to " + name + " (Ctrl+S saves them, Ctrl+Z shows the file)", false);
}

}  // namespace fx::viewer
