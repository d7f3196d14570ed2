// SPDX-License-Identifier: MIT
#include "viewer/program_specialiser.h"
#include "viewer/viewer_window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "fx/glsl_validator.h"

namespace fx::viewer {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// "node.param" -> the codegen's (node, param); a node id has no '.' (a group path uses '/').
std::set<std::pair<std::string, std::string>> live_params(const std::set<std::string>& live) {
  std::set<std::pair<std::string, std::string>> out;
  for (const std::string& key : live) {
    const size_t dot = key.find('.');
    out.insert({key.substr(0, dot), key.substr(dot + 1)});
  }
  return out;
}

std::string joined(const std::set<std::string>& keys) {
  std::string out;
  for (const std::string& k : keys) out += (out.empty() ? "" : ", ") + k;
  return out;
}

}  // namespace

ProgramSpecialiser::ProgramSpecialiser(GLFWwindow* share, bool enabled, bool log, bool warm) : log_(log), warm_(warm) {
  if (!enabled) return;
  // GLFW windows are made on the main thread; the worker only makes this one's context current.
  context_ = create_worker_context(share, "fxplorer baker");
  if (context_ == nullptr) {
    // Without a second context there is nothing to compile on; the uniform program stays.
    std::cerr << "fxplorer view: no shared GL context for baked programs; params stay uniforms\n";
    return;
  }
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
      // One result at a time: the frame takes it before the worker starts another job.
      wake_.wait(lock, [&] { return quit_ || (job_.has_value() && !result_.has_value()); });
      if (quit_) break;
      job = std::move(*job_);
      job_.reset();
    }
    Result r;
    r.ticket = job.ticket;
    r.warm = job.warm;
    r.general = job.general;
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

bool ProgramSpecialiser::params_changed(Renderer& renderer, const GeneratedShader& uniform, const Graph& graph,
                                        const NodeLibrary& library, double now) {
  // A job the worker has not taken yet still finishes: the schedule drops it if it is stale.
  editor::ProgramValues values = editor::program_values(graph);
  const bool back_to_uniform = schedule_.params_changed(now, values);
  // Values baked before (an undo): their baked program beats a warm drag program or the uniform one.
  if (take_cached_bake(renderer, graph, library)) return true;
  if (!back_to_uniform) return false;
  const auto t0 = Clock::now();
  const auto& edited = schedule_.last_edit();
  if (context_ != nullptr && edited && schedule_.has_warm(*edited)) {
    // The first edit of a drag whose program was made while the graph was still.
    try {
      CodegenOptions options{Target::GlslBaked, false};
      options.live_params = live_params(*edited);
      GeneratedShader shader = generate_shader(graph, library, options);
      if (renderer.has_program(shader.hash)) {
        renderer.set_shader(shader);  // from the cache: no compile
        schedule_.take_warm(*edited);
        ++warm_swaps_;
        note_swap({std::move(values), *edited}, "warm", t0);
        swap_drawn_next_ = false;  // an edit swaps before this frame's draw: time that draw too
        return true;
      }
    } catch (const std::exception& e) {
      if (log_) std::cerr << "fxplorer view: warm drag program not used: " << e.what() << '\n';
    }
  }
  renderer.set_shader(uniform);  // cached since the rebuild: no compile
  slowest_swap_seconds_ = std::max(slowest_swap_seconds_, since(t0));
  active_name_ = "uniform";
  if (log_) std::cerr << "fxplorer view: program: uniform (a param changed)\n";
  return true;
}

bool ProgramSpecialiser::take_cached_bake(Renderer& renderer, const Graph& graph, const NodeLibrary& library) {
  if (context_ == nullptr || schedule_.active() == editor::BakeSchedule::Program::Baked || schedule_.dragging())
    return false;
  const auto t0 = Clock::now();
  try {
    GeneratedShader shader = generate_shader(graph, library, {Target::GlslBaked, false});
    if (!renderer.has_program(shader.hash)) return false;
    renderer.set_shader(shader);  // from the cache: no compile
    schedule_.take_cached_bake();
  } catch (const std::exception&) {
    return false;  // the bake reports it, once the graph is still
  }
  note_swap({editor::program_values(graph), {}}, "from the cache at an edit", t0);
  swap_drawn_next_ = false;  // swapped before this frame's draw: time that draw too
  return true;
}

void ProgramSpecialiser::took_general(const std::string& moved, bool cached) {
  ++(cached ? general_taken_ : general_compiled_);
  if (log_)
    std::cerr << "fxplorer view: uniform program: general (" << moved << " left its fast value; "
              << (cached ? "from the cache" : "compiled on the UI thread") << ")\n";
}

void ProgramSpecialiser::post(Job job) {
  {
    std::lock_guard lock(mutex_);
    if (job_ && job_->general) {
      // Not started: made again once the worker is free, unless a rebuild came since.
      general_in_flight_ = false;
      if (general_rebuild_ == rebuilds_ && !general_) general_ = std::move(job_->shader);
    } else if (job_ && job_->ticket < 0) {
      enum_in_flight_ = false;  // a warm enum job not started: dropped
    }
    job_ = std::move(job);
  }
  wake_.notify_one();
}

void ProgramSpecialiser::set_selection(const Graph& graph, const NodeLibrary& library,
                                       const std::set<std::string>& selection) {
  if (context_ == nullptr || !warm_ || selection_ == selection) return;
  selection_ = selection;
  schedule_.set_warm_hints(editor::drag_hints(graph, library, selection, editor::kMaxWarmPrograms));
  enum_hints_ = editor::enum_hints(graph, library, selection, editor::kMaxWarmEnumPrograms);
  enum_next_ = 0;
}

void ProgramSpecialiser::start_enum_warming(Renderer& renderer, const Graph& graph, const NodeLibrary& library,
                                            double now) {
  if (enum_in_flight_ || !schedule_.settled(now)) return;
  while (enum_next_ < enum_hints_.size()) {
    const editor::EnumHint& hint = enum_hints_[enum_next_++];
    Graph variant = graph;
    Node* node = variant.find(hint.node);
    if (node == nullptr) continue;
    node->params[hint.param] = hint.option;
    try {
      GeneratedShader shader = generate_shader(variant, library, {Target::GlslLive, false});
      if (renderer.has_program(shader.hash)) continue;  // the uniform program of a choice made before
      enum_in_flight_ = true;
      enum_rebuild_ = rebuilds_;
      enum_name_ = hint.node + "." + hint.param + " = " + std::get<std::string>(hint.option);
      post(Job{--enum_ticket_, std::move(shader), true});
      return;
    } catch (const std::exception&) {
      // a choice that does not generate: choosing it reports the problem itself
    }
  }
}

bool ProgramSpecialiser::swap_in(Renderer& renderer, long ticket, GeneratedShader shader, PreparedProgram program,
                                 const std::string& how) {
  if (!schedule_.finished(ticket, true)) return false;
  const auto t0 = Clock::now();
  if (program) renderer.set_shader(shader, std::move(program));
  else renderer.set_shader(shader);  // the cache holds it: no compile
  // Its uniforms start at the values it was generated with (a drag has moved them since): the
  // caller writes the graph's (frame returns true).
  note_swap(std::move(pending_), how, t0);
  return true;
}

void ProgramSpecialiser::note_swap(Made made, const std::string& how, Clock::time_point t0) {
  slowest_swap_seconds_ = std::max(slowest_swap_seconds_, since(t0));
  active_made_ = std::move(made);
  active_name_ = active_made_.live.empty() ? "baked" : "drag: " + joined(active_made_.live);
  swapped_at_ = Clock::now();
  if (log_)
    std::cerr << "fxplorer view: program: " << active_name_ << " (" << how << ", swap "
              << static_cast<int>(since(t0) * 1e3) << " ms)\n";
}

bool ProgramSpecialiser::frame(Renderer& renderer, const Graph& graph, const NodeLibrary& library, double now) {
  if (context_ == nullptr) return false;
  if (swapped_at_ != Clock::time_point{} && !std::exchange(swap_drawn_next_, true)) {
    // not yet: the swap was made by this frame's edit (params_changed) and is drawn after this
  } else if (swapped_at_ != Clock::time_point{}) {
    // The whole frame that drew the new program first (a driver may still compile at a first draw).
    const double seconds = since(swapped_at_);
    slowest_first_frame_seconds_ = std::max(slowest_first_frame_seconds_, seconds);
    if (log_)
      std::cerr << "fxplorer view: the frame that swapped the " << (active_made_.live.empty() ? "baked" : "drag")
                << " program in took " << static_cast<int>(seconds * 1e3) << " ms\n";
    swapped_at_ = {};
  }
  if (schedule_.active() != editor::BakeSchedule::Program::Uniform) {
    // Every edit goes through params_changed first; a frame of other values means one did not.
    const auto changed = editor::changed_params(active_made_.values, editor::program_values(graph));
    if (!changed ||
        !std::includes(active_made_.live.begin(), active_made_.live.end(), changed->begin(), changed->end()))
      ++stale_frames_;
    if (schedule_.active() == editor::BakeSchedule::Program::Drag) ++drag_frames_;
  }
  std::optional<Result> done;
  {
    std::lock_guard lock(mutex_);
    done.swap(result_);
  }
  if (done) wake_.notify_one();  // the worker may take the next job
  if (done && done->general) {
    general_in_flight_ = false;
    if (done->error.empty() && general_rebuild_ == rebuilds_) {
      renderer.keep_program(done->shader, std::move(done->program));
      ++general_kept_;
      if (log_)
        std::cerr << "fxplorer view: general uniform program ready (compile "
                  << static_cast<int>(done->compile_seconds * 1e3) << " ms on the worker)\n";
    } else if (!done->error.empty() && log_) {
      std::cerr << "fxplorer view: general uniform program failed on the worker: " << done->error << '\n';
    }
    done.reset();
  } else if (done && done->ticket < 0) {
    // A warm enum program: into the cache if it is still of this graph.
    enum_in_flight_ = false;
    if (done->error.empty() && enum_rebuild_ == rebuilds_) {
      renderer.keep_program(done->shader, std::move(done->program));
      ++enum_kept_;
      if (log_)
        std::cerr << "fxplorer view: warm enum program ready: " << enum_name_ << " (compile "
                  << static_cast<int>(done->compile_seconds * 1e3) << " ms on the worker)\n";
    }
    done.reset();
  }
  bool swapped = false;
  if (done) {
    if (!done->error.empty() && log_) std::cerr << "fxplorer view: bake failed: " << done->error << '\n';
    slowest_validate_seconds_ = std::max(slowest_validate_seconds_, done->validate_seconds);
    slowest_compile_seconds_ = std::max(slowest_compile_seconds_, done->compile_seconds);
    if (done->warm) {
      if (!done->error.empty() && log_) std::cerr << "fxplorer view: warm drag program failed: " << done->error << '\n';
      if (schedule_.warm_finished(done->ticket, done->error.empty())) {
        renderer.keep_program(done->shader, std::move(done->program));
        if (log_)
          std::cerr << "fxplorer view: warm drag program ready: " << joined(pending_.live) << " (compile "
                    << static_cast<int>(done->compile_seconds * 1e3) << " ms on the worker)\n";
      }
    } else if (!done->error.empty()) schedule_.finished(done->ticket, false);
    else
      swapped = swap_in(renderer, done->ticket, std::move(done->shader), std::move(done->program),
                        "glslang " + std::to_string(static_cast<int>(done->validate_seconds * 1e3)) + " ms, compile " +
                            std::to_string(static_cast<int>(done->compile_seconds * 1e3)) + " ms on the worker");
  }
  // The general uniform program goes first: the worker is free (nothing of the schedule's in
  // flight, no warm enum program), and the bake waits 0.4 s of stillness anyway.
  if (general_ && !general_in_flight_ && !enum_in_flight_ && !schedule_.in_flight()) {
    if (renderer.has_program(general_->hash)) general_.reset();  // made before (an undo of a rebuild)
    else {
      general_in_flight_ = true;
      Job job{--enum_ticket_, std::move(*general_), true};
      job.general = true;
      general_.reset();
      post(std::move(job));
    }
  }
  if (auto request = schedule_.start(now)) {
    try {
      CodegenOptions options{Target::GlslBaked, false};
      options.live_params = live_params(request->live);
      GeneratedShader shader = generate_shader(graph, library, options);
      pending_ = {editor::program_values(graph), request->live};
      if (request->warm) {
        if (renderer.has_program(shader.hash)) schedule_.warm_finished(request->ticket, true);  // kept already
        else {
          post(Job{request->ticket, std::move(shader), true});
        }
      } else if (renderer.has_program(shader.hash)) {
        // Made before with these constants (its uniforms are the live params): no worker.
        if (swap_in(renderer, request->ticket, std::move(shader), {}, "reused from the cache")) {
          swapped = true;
          if (!request->live.empty()) ++drag_reused_;
        }
      } else {
        post(Job{request->ticket, std::move(shader)});
      }
    } catch (const std::exception& e) {
      if (request->warm) schedule_.warm_finished(request->ticket, false);
      else schedule_.finished(request->ticket, false);
      if (log_) std::cerr << "fxplorer view: bake failed: " << e.what() << '\n';
    }
  }
  start_enum_warming(renderer, graph, library, now);
  return swapped;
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
    << static_cast<int>(slowest_first_frame_seconds_ * 1e3) << " ms; drag programs: " << c.drag_started << " started, "
    << c.drag_swapped_in << " swapped in (" << drag_reused_ << " reused from the cache, " << warm_swaps_ << " warm), "
    << drag_frames_ << " frames drawn with one; warm drag programs: " << c.warm_started << " started, " << c.warm_kept
    << " kept"
    << "; warm enum programs: " << enum_kept_
    << " kept; baked programs taken from the cache at an edit: " << c.cached_bakes
    << "; general uniform programs: " << general_kept_ << " made on the worker, " << general_taken_
    << " taken from the cache, " << general_compiled_ << " compiled on the UI thread";
  return s.str();
}

}  // namespace fx::viewer
