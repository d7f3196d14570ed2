// SPDX-License-Identifier: MIT
// The viewer: one loop that polls input (GLFW or a replay file), draws the ImGui panels, applies
// their commands to the document, regenerates the shader on topology changes (keeping the last
// good one on errors), and accumulates the fractal progressively behind the panels.
#include "viewer/viewer.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <imgui_internal.h>  // ErrorCheckEndFrameRecover: the frame's exception boundary

#include <iostream>
#include <thread>

#include "fx/graph_io.h"
#include "model/new_graph.h"
#include "viewer/viewer_window.h"

namespace fx::viewer {

void Viewer::apply_replay(const editor::ReplayFrame& f) {
  replay_.push_input(f, ViewerWindow::input());
  if (!f.throw_message.empty()) injected_throw_ = f.throw_message;
  if (!f.dropped.empty()) ViewerWindow::queue_dropped(f.dropped);
}

int Viewer::run() {
  library_ = options_.load_library();
  if (!options_.source_node_dir.empty()) watched_dirs_.push_back(options_.source_node_dir);
  watched_dirs_.insert(watched_dirs_.end(), options_.user_node_dirs.begin(), options_.user_node_dirs.end());
  if (!options_.replay.empty()) replay_.load(options_.replay);
  // Bad input: exit 2 before a window opens.
  Graph first =
      options_.create_graph_file ? editor::new_graph_template() : load_graph_file(options_.graph_file, library_);

  ViewerWindow window(options_.width, options_.height, options_.frames > 0 || !replay_.empty());
  window_ = window.get();
  ViewerWindow::ignore_window_input(!replay_.empty());  // a replay is the only input
  fonts_.load(15.0f);
  canvas_.set_fonts(&fonts_);
  window.start_backends();
  // GL objects go before the context, however run() ends (an exception included).
  struct ReleaseGl {
    Viewer& v;
    ~ReleaseGl() {
      v.specialiser_.reset();
      v.library_panel_.reset();  // its worker's window and the thumbnails' textures
      v.shot_.reset();
      v.ui_layer_.reset();
      v.progressive_.reset();
      v.previews_.reset();
      v.probe_.reset();
      v.renderer_.reset();
    }
  } release_gl{*this};

  int code = 0;
  {
    renderer_ = std::make_unique<Renderer>();
    specialiser_ = std::make_unique<ProgramSpecialiser>(window_, options_.bake, options_.frames > 0 || !replay_.empty(),
                                                        options_.warm);
    probe_ = std::make_unique<DistanceProbe>();
    progressive_ = std::make_unique<ProgressiveView>(*renderer_, options_.max_samples, options_.moving_scale);
    previews_ = std::make_unique<NodePreviews>();
    ui_layer_ = std::make_unique<UiLayer>();
    shot_size_[0] = options_.shot_width;
    shot_size_[1] = options_.shot_height;
    shot_samples_ = options_.shot_samples;
    load_recent();
    if (options_.create_graph_file) {
      open_document(std::move(first), options_.graph_file);
      // Unsaved from the start, titled after its file: closing asks, Ctrl+S creates it.
      apply({editor::SetGraphInfo{options_.graph_file.stem().string(), "", ""}}, false, "");
      set_status(options_.graph_file.string() + " does not exist yet: a new graph; Ctrl+S creates it", false);
    } else {
      open_loaded(std::move(first), options_.graph_file, /*at_start=*/true);
    }
    if (!fonts_.message().empty()) set_status(fonts_.message(), false);
    node_stamp_ = node_dirs_stamp(watched_dirs_);
    offer_recovery();

    const int total_frames =
        options_.frames > 0 ? options_.frames : (replay_.empty() ? 0 : static_cast<int>(replay_.size()) + 2);
    Clock::time_point last = Clock::now();
    long long moving_frames = 0;
    double moving_seconds = 0.0;
    double moving_wall_seconds = 0.0;  // whole frames (events, UI, render, present) while moving
    while (true) {
      glfwPollEvents();
      if (glfwWindowShouldClose(window_)) {
        commit_camera();
        // --frames runs end without asking; a replay asks, as a user is asked.
        if (doc_->dirty() && (total_frames == 0 || !replay_.empty())) {
          glfwSetWindowShouldClose(window_, GLFW_FALSE);
          pending_ = Pending::Close;
          want_unsaved_prompt_ = true;
        } else {
          break;
        }
      }
      // The exception boundary: nothing from an edit, a reload, a paste or a menu action ends the
      // viewer; it becomes a status line and the last good graph and image stay.
      auto survive = [&](const std::exception& e) {
        set_status(std::string("internal error (kept the last good state): ") + e.what(), true);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
      };
      try {
        if (auto dropped = window.take_dropped(); !dropped.empty())
          request_open(dropped.back());  // one document at a time
        watch_files();
        poll_screenshot_write();
      } catch (const std::exception& e) {
        survive(e);
      }

      const double dt = seconds_since(last);
      last = Clock::now();
      last_frame_seconds_ = dt;
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      const editor::ReplayFrame* step = replay_.step();
      if (step) apply_replay(*step);
      begin_input_frame();
      ImGui::NewFrame();
      after_new_frame();
      bool moving = false;
      auto t0 = Clock::now();
      try {
        draw_ui();
        draw_screenshot_progress();
        moving = camera_input(dt) || restart_;
        t0 = Clock::now();
        render_fractal(moving);
      } catch (const std::exception& e) {
        ImGui::ErrorCheckEndFrameRecover(nullptr);  // End() the windows and popups the throw left open
        // ...and what was pushed outside any window (the Nodes panel's padding).
        for (ImGuiContext& g = *ImGui::GetCurrentContext(); g.StyleVarStack.Size > 0;) ImGui::PopStyleVar();
        for (ImGuiContext& g = *ImGui::GetCurrentContext(); g.ColorStack.Size > 0;) ImGui::PopStyleColor();
        survive(e);
      }
      ImGui::Render();
      try {
        autosave();  // this frame's edits, handed to the autosave thread at once
      } catch (const std::exception& e) {
        survive(e);
      }
      // A still picture's frame is kept whole and copied while nothing in it changes.
      const bool still_picture = !moving && progressive_->has_picture() && has_shader_;
      ui_layer_->present(ImGui::GetDrawData(), options_.ui_cache, still_picture, progressive_->picture_serial(),
                         [&](GLuint target) {
                           if (progressive_->has_picture() && has_shader_) return progressive_->present(target);
                           const float black[4] = {0, 0, 0, 1};
                           glBindFramebuffer(GL_FRAMEBUFFER, target);
                           glClearBufferfv(GL_COLOR, 0, black);
                         });
      if (moving) {
        glFinish();
        ++moving_frames;
        moving_seconds += seconds_since(t0);  // render + UI time of moving frames
        moving_wall_seconds += dt;
      }
      if (step && !step->screenshot.empty()) write_window_screenshot(step->screenshot);
      ++frames_;
      if (total_frames > 0 && frames_ >= total_frames && !options_.screenshot.empty())
        write_window_screenshot(options_.screenshot);
      glfwSwapBuffers(window_);
      if (options_.min_frame_ms > 0)  // --frame-ms: as slow as a loaded machine; input queues up meanwhile
        std::this_thread::sleep_until(last + std::chrono::milliseconds(options_.min_frame_ms));
      presented_.add(moving ? editor::PresentedFrames::Moving
                            : (shot_ ? editor::PresentedFrames::Screenshot : editor::PresentedFrames::Still),
                     seconds_since(last));

      ++fps_frames_;
      if (double s = seconds_since(fps_start_); s >= 0.5) {
        fps_ = fps_frames_ / s;
        fps_frames_ = 0;
        fps_start_ = Clock::now();
      }
      // A held replay step (wait-file, sleep) repeats and does not count towards --frames.
      if (step && replay_.end_frame() && total_frames > 0) --frames_;
      if (total_frames > 0 && frames_ >= total_frames) break;
      if (options_.until_still && replay_.done() && !shot_ && !shot_write_.valid() && progressive_->still_done()) break;
    }
    if (total_frames > 0) {
      std::cerr << "fxplorer view: " << frames_ << " frames; " << moving_frames << " moving frames at "
                << (moving_seconds > 0 ? moving_frames / moving_seconds : 0.0) << " fps (render + UI; "
                << (moving_wall_seconds > 0 ? moving_frames / moving_wall_seconds : 0.0) << " fps whole frames; target "
                << static_cast<int>(progressive_->target_width() * progressive_->moving_scale()) << "x"
                << static_cast<int>(progressive_->target_height() * progressive_->moving_scale()) << " of "
                << progressive_->target_width() << "x" << progressive_->target_height() << "); "
                << (has_shader_ ? renderer_->gl_renderer() : "") << '\n';
      std::cerr << "fxplorer view: "
                << progressive_->stats().report(renderer_->accumulation_stats().slowest_draw_seconds) << "; "
                << shot_frames_total_ << " UI frames while screenshot jobs rendered\n";
      std::cerr << "fxplorer view: " << presented_.report() << '\n';
      std::cerr << "fxplorer view: ui layer: " << ui_layer_->redraws() << " frames rasterised the panels, "
                << ui_layer_->reuses() << " reused them, " << ui_layer_->partial_redraws()
                << " redrew only a changed part; " << ui_layer_->frames_composed()
                << " still frames composed, the others copied\n";
      std::cerr << "fxplorer view: " << specialiser_->report(*renderer_) << '\n';
      std::cerr << "fxplorer view: timeline: " << frames_played_ << " frames played; " << shader_builds_
                << " shader builds, " << shader_builds_playing_ << " while playing; " << stale_fast_frames_
                << " uniform frames with a moved fast constant\n";
      if (library_panel_) std::cerr << "fxplorer view: library: " << library_panel_->report() << '\n';
    }
    remove_recovery();  // a clean exit: nothing to recover
  }
  window_ = nullptr;
  return code;
}

int run_viewer(const ViewerOptions& options) {
  Viewer viewer(options);
  return viewer.run();
}

}  // namespace fx::viewer
