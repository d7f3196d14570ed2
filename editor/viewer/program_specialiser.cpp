#include "viewer/program_specialiser.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <chrono>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "fx/glsl_validator.h"

namespace fx::viewer {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// What a baked program bakes: every node's params but the camera (a uniform in it too).
std::vector<std::map<std::string, Value>> baked_values(const Graph& graph) {
  std::vector<std::map<std::string, Value>> out;
  for (const Node& n : graph.nodes) {
    out.push_back(n.params);
    if (n.id == graph.output) std::erase_if(out.back(), [](const auto& kv) { return kv.first.starts_with("camera_"); });
  }
  return out;
}

}  // namespace

ProgramSpecialiser::ProgramSpecialiser(GLFWwindow* share, bool enabled, bool log) : log_(log) {
  if (!enabled) return;
  // GLFW windows are made on the main thread; the worker only makes this one's context current.
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);  // the renderer's GL 4.5 core, as the viewer's
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  context_ = glfwCreateWindow(1, 1, "fxplorer baker", nullptr, share);
  glfwDefaultWindowHints();
  if (context_ == nullptr) {
    // Without a second context there is nothing to compile on; the uniform program stays.
    std::cerr << "fxplorer view: no shared GL context for baked programs; params stay uniforms\n";
    return;
  }
  glfwMakeContextCurrent(share);
  worker_ = std::thread([this] { work(); });
}

ProgramSpecialiser::~ProgramSpecialiser() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
  result_.reset();  // its program is deleted with the viewer's context current
  if (context_ != nullptr) glfwDestroyWindow(context_);
}

void ProgramSpecialiser::work() {
  glfwMakeContextCurrent(context_);
  while (true) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return quit_ || job_.has_value(); });
      if (quit_) break;
      job = std::move(*job_);
      job_.reset();
    }
    Result r;
    r.ticket = job.ticket;
    auto t0 = Clock::now();
    try {
      const ValidationResult checked = validate_generated(job.shader);
      r.validate_seconds = since(t0);
      if (!checked.ok) throw std::runtime_error("glslang: " + checked.log.substr(0, 200));
      t0 = Clock::now();
      r.program = prepare_program(job.shader);
      r.compile_seconds = since(t0);
      r.shader = std::move(job.shader);
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    std::lock_guard lock(mutex_);
    result_ = std::move(r);
  }
  glfwMakeContextCurrent(nullptr);
}

bool ProgramSpecialiser::graph_changed(Renderer& renderer, const GeneratedShader& uniform, double now) {
  {
    std::lock_guard lock(mutex_);
    job_.reset();  // not started yet: never will be
  }
  if (!schedule_.graph_changed(now)) return false;
  const auto t0 = Clock::now();
  renderer.set_shader(uniform);  // cached since the rebuild: no compile
  slowest_swap_seconds_ = std::max(slowest_swap_seconds_, since(t0));
  if (log_) std::cerr << "fxplorer view: program: uniform (a param changed)\n";
  return true;
}

bool ProgramSpecialiser::frame(Renderer& renderer, const Graph& graph, const NodeLibrary& library, double now) {
  if (context_ == nullptr) return false;
  if (swapped_at_ >= 0.0) {
    // The whole frame that drew the new program first (a driver may still compile at a first draw).
    slowest_first_frame_seconds_ = std::max(slowest_first_frame_seconds_, now - swapped_at_);
    if (log_)
      std::cerr << "fxplorer view: the frame that swapped the baked program in took "
                << static_cast<int>((now - swapped_at_) * 1e3) << " ms\n";
    swapped_at_ = -1.0;
  }
  if (schedule_.active() == editor::BakeSchedule::Program::Baked) {
    // Every edit goes through graph_changed first; a baked frame of other values means one did not.
    if (baked_values(graph) != baked_params_) ++stale_frames_;
  }
  std::optional<Result> done;
  {
    std::lock_guard lock(mutex_);
    done.swap(result_);
  }
  bool swapped = false;
  if (done) {
    if (!done->error.empty() && log_) std::cerr << "fxplorer view: bake failed: " << done->error << '\n';
    slowest_validate_seconds_ = std::max(slowest_validate_seconds_, done->validate_seconds);
    slowest_compile_seconds_ = std::max(slowest_compile_seconds_, done->compile_seconds);
    if (schedule_.finished(done->ticket, done->error.empty())) {
      const auto t0 = Clock::now();
      renderer.set_shader(done->shader, std::move(done->program));
      slowest_swap_seconds_ = std::max(slowest_swap_seconds_, since(t0));
      baked_params_ = std::move(pending_params_);
      swapped = true;
      swapped_at_ = now;
      if (log_)
        std::cerr << "fxplorer view: program: baked (glslang " << static_cast<int>(done->validate_seconds * 1e3)
                  << " ms, compile " << static_cast<int>(done->compile_seconds * 1e3) << " ms on the worker, swap "
                  << static_cast<int>(since(t0) * 1e3) << " ms)\n";
    }
  }
  if (auto ticket = schedule_.start(now)) {
    try {
      Job job{*ticket, generate_shader(graph, library, {Target::GlslBaked, false})};
      pending_params_ = baked_values(graph);
      {
        std::lock_guard lock(mutex_);
        job_ = std::move(job);
      }
      wake_.notify_one();
    } catch (const std::exception& e) {
      schedule_.finished(*ticket, false);
      if (log_) std::cerr << "fxplorer view: bake failed: " << e.what() << '\n';
    }
  }
  return swapped;
}

const char* ProgramSpecialiser::active_name() const {
  return schedule_.active() == editor::BakeSchedule::Program::Baked ? "baked" : "uniform";
}

std::string ProgramSpecialiser::report(const Renderer& renderer) const {
  const auto& c = schedule_.counts();
  std::ostringstream s;
  s << "program: " << active_name() << "; " << c.started << " bakes started, " << c.swapped_in << " swapped in, "
    << c.back_to_uniform << " back to uniform, " << c.stale << " stale, " << c.failed << " failed; " << stale_frames_
    << " baked frames with stale values; the renderer compiled " << renderer.compiled_programs()
    << " programs itself, caches " << renderer.cached_programs() << "; slowest swap "
    << static_cast<int>(slowest_swap_seconds_ * 1e3) << " ms, worker glslang "
    << static_cast<int>(slowest_validate_seconds_ * 1e3) << " ms, compile "
    << static_cast<int>(slowest_compile_seconds_ * 1e3) << " ms, slowest frame that swapped one in "
    << static_cast<int>(slowest_first_frame_seconds_ * 1e3) << " ms";
  return s.str();
}

}  // namespace fx::viewer
