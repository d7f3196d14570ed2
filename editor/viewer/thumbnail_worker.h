// SPDX-License-Identifier: MIT
#pragma once
// The Library panel's thumbnails, rendered off the UI thread: a worker with a hidden GLFW window's
// GL context of its own compiles each thumbnail's program, draws one sample and hands that
// picture back at once, then the full samples, and writes the cache file. The UI thread only
// generates the shader (milliseconds) and uploads what comes back. On llvmpipe the compile is
// most of a thumbnail's cost (0.4-0.8 s of 0.5-1.1 s for the examples at 128x96) and used to hold
// the UI thread up; here it runs beside the picture. Without a second context the request is
// rendered on the caller's thread, as before.
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "fx/codegen.h"
#include "fx/image.h"
#include "fx/renderer.h"

struct GLFWwindow;

namespace fx::viewer {

class ThumbnailWorker {
 public:
  struct Request {
    std::string key;
    GeneratedShader shader;
    RenderSettings settings;           // the full render; the first picture is its first sample
    std::filesystem::path cache_file;  // written when the full render ends ("" = none)
    std::string graph_json;            // carried by the cache file
  };
  struct Result {
    std::string key;
    std::optional<Image> image;  // opaque; none on failure
    bool final = false;          // the full samples (else the one-sample picture)
    std::string error;           // first line of what went wrong
    double compile_seconds = 0;  // the program's (first picture)
    double seconds = 0;          // the picture's render
  };

  // Makes the worker's context (a hidden window sharing `share`'s objects); call on the thread
  // that owns `share`, with its context current; that context is current again on return.
  explicit ThumbnailWorker(GLFWwindow* share);
  ~ThumbnailWorker();
  ThumbnailWorker(const ThumbnailWorker&) = delete;
  ThumbnailWorker& operator=(const ThumbnailWorker&) = delete;

  // One request at a time: false while one is in flight (or its results wait to be taken).
  bool idle() const;
  void submit(Request request);
  // The results of the request in flight, in order (the one-sample picture, then the final one).
  std::optional<Result> take();

  // What take() has handed out so far.
  struct Counts {
    int first = 0, final = 0, failed = 0;
    bool on_worker = false;  // a worker thread renders (else the caller's thread)
    // Seconds summed over the final thumbnails: the program's compile, the one-sample picture,
    // the full render (the cache write included).
    double compile = 0, first_sample = 0, full = 0;
  };
  const Counts& counts() const { return counts_; }

 private:
  void work();
  // Renders `request` with `renderer`, handing each picture to `deliver`.
  static void render(Renderer& renderer, const Request& request, const std::function<void(Result)>& deliver);

  GLFWwindow* context_ = nullptr;
  std::thread worker_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Request> request_;
  std::vector<Result> results_;
  bool busy_ = false, quit_ = false;
  std::unique_ptr<Renderer> inline_renderer_;  // no worker: the caller's thread renders
  Counts counts_;
};

}  // namespace fx::viewer
