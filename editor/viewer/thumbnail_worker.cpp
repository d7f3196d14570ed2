// SPDX-License-Identifier: MIT
#include "viewer/thumbnail_worker.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <chrono>
#include <functional>
#include <iostream>

#include "thumbnail_render.h"
#include "viewer/viewer_window.h"

namespace fx::viewer {

ThumbnailWorker::ThumbnailWorker(GLFWwindow* share) {
  context_ = create_worker_context(share, "fxplorer thumbnails");
  if (context_ == nullptr) {
    std::cerr << "fxplorer view: no second GL context for the Library's thumbnails; they render between frames\n";
    return;
  }
  worker_ = std::thread([this] { work(); });
}

ThumbnailWorker::~ThumbnailWorker() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
  inline_renderer_.reset();
  if (context_ != nullptr) glfwDestroyWindow(context_);
}

bool ThumbnailWorker::idle() const {
  std::lock_guard lock(mutex_);
  return !busy_ && results_.empty();
}

void ThumbnailWorker::submit(Request request) {
  if (!worker_.joinable()) {  // no second context: render here, now
    if (!inline_renderer_) inline_renderer_ = std::make_unique<Renderer>();
    render(*inline_renderer_, request, [this](Result r) { results_.push_back(std::move(r)); });
    return;
  }
  {
    std::lock_guard lock(mutex_);
    request_ = std::move(request);
    busy_ = true;
  }
  wake_.notify_all();
}

std::optional<ThumbnailWorker::Result> ThumbnailWorker::take() {
  std::lock_guard lock(mutex_);
  if (results_.empty()) return std::nullopt;
  Result r = std::move(results_.front());
  results_.erase(results_.begin());
  counts_.on_worker = worker_.joinable();
  ++(!r.image ? counts_.failed : r.final ? counts_.final : counts_.first);
  if (r.image && !r.final) counts_.compile += r.compile_seconds, counts_.first_sample += r.seconds;
  if (r.image && r.final) counts_.full += r.seconds;
  return r;
}

void ThumbnailWorker::render(Renderer& renderer, const Request& request, const std::function<void(Result)>& deliver) {
  try {
    using Clock = std::chrono::steady_clock;
    const auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
    auto t0 = Clock::now();
    renderer.set_shader(request.shader);
    const double compile = since(t0);
    t0 = Clock::now();
    RenderSettings first = request.settings;
    first.samples = 1;
    Image quick = renderer.render(first);
    cli::make_opaque(quick);
    deliver({request.key, std::move(quick), false, {}, compile, since(t0)});
    t0 = Clock::now();
    Image image = renderer.render(request.settings);
    cli::make_opaque(image);
    try {
      if (!request.cache_file.empty()) cli::write_thumbnail(image, request.cache_file, request.graph_json);
    } catch (const std::exception&) {
      // A cache that cannot be written costs a render next time, nothing else.
    }
    deliver({request.key, std::move(image), true, {}, 0.0, since(t0)});
  } catch (const std::exception& e) {
    const std::string why = e.what();
    deliver({request.key, std::nullopt, true, why.substr(0, why.find('\n'))});
  }
}

void ThumbnailWorker::work() {
  glfwMakeContextCurrent(context_);
  {
    std::unique_ptr<Renderer> renderer;
    while (true) {
      Request request;
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return quit_ || request_.has_value(); });
        if (quit_) break;
        request = std::move(*request_);
        request_.reset();
      }
      try {
        if (!renderer) renderer = std::make_unique<Renderer>();
        render(*renderer, request, [this](Result r) {
          std::lock_guard lock(mutex_);
          results_.push_back(std::move(r));
        });
      } catch (const std::exception& e) {  // no renderer in this context
        std::lock_guard lock(mutex_);
        results_.push_back({request.key, std::nullopt, true, e.what()});
      }
      std::lock_guard lock(mutex_);
      busy_ = false;
    }
  }  // the renderer's objects go with the worker's context current
  glfwMakeContextCurrent(nullptr);
}

}  // namespace fx::viewer
