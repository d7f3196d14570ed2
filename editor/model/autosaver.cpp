// SPDX-License-Identifier: MIT
// The autosave thread (autosaver.h).
#include "model/autosaver.h"

#include <chrono>
#include <exception>
#include <utility>

#include "fx/graph_io.h"

namespace fx::editor {

Autosaver::Autosaver(RecoveryFile file, double quiet, double longest_wait)
    : file_(std::move(file)), schedule_(quiet, longest_wait), thread_([this] { run(); }) {}

Autosaver::~Autosaver() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

double Autosaver::now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Autosaver::update(long revision, bool dirty, const std::filesystem::path& document, const Graph& graph) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (revision == revision_ && dirty == dirty_) return;
  if (revision != revision_) graph_ = graph;
  revision_ = revision;
  dirty_ = dirty;
  document_ = document;
  schedule_.due(now(), revision_, dirty_);  // the edit's time
}

void Autosaver::remove() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return !writing_; });
  dirty_ = false;
  schedule_.due(now(), revision_, false);
  file_.remove();
  on_disk_ = false;
}

bool Autosaver::on_disk() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return on_disk_;
}

std::string Autosaver::take_error() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(error_, {});
}

void Autosaver::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    if (schedule_.due(now(), revision_, dirty_)) {
      schedule_.started(revision_);
      const Graph graph = graph_;
      const std::filesystem::path document = document_;
      writing_ = true;
      lock.unlock();
      std::string error;
      try {
        file_.write(document, serialize_graph(graph));
      } catch (const std::exception& e) {
        error = e.what();
      }
      lock.lock();
      writing_ = false;
      if (error.empty()) on_disk_ = true;
      else error_ = error;
      changed_.notify_all();
      continue;
    }
    // 20 checks a second are plenty for marks 1 s and 1.5 s after an edit.
    changed_.wait_for(lock, std::chrono::milliseconds(50));
  }
}

}  // namespace fx::editor
