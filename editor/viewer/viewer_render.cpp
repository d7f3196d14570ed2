// SPDX-License-Identifier: MIT
// What the viewer renders: the progressive picture each frame, F12 screenshots as background jobs
// stepped a frame budget at a time, window screenshots (tests) and shader export.
#include "viewer/viewer.h"

#include <epoxy/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <future>
#include <memory>
#include <stdexcept>

#include "fx/glsl_validator.h"
#include "fx/graph_io.h"
#include "fx/image_io.h"

namespace fx::viewer {

// The progressive display (ProgressiveView) gets the frame's render budget, unless a menu or
// popup is open (the UI comes first). An F12 job takes the budget two frames in three, so the
// view still sharpens meanwhile; a moving camera still gets its low-resolution pass.
void Viewer::render_fractal(bool moving) {
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(window_, &fw, &fh);
  if (fw <= 0 || fh <= 0 || !has_shader_) return;
  const bool popup_open = ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
  const bool job_turn = shot_ != nullptr && (moving || shot_->turns++ % 3 != 2);
  // A specialised program swapped in draws on into the same accumulation: the params (a drag
  // program's uniforms moved since it was generated), the live camera and the animated params at
  // the timeline's time, no restart.
  specialiser_->set_selection(doc_->graph(), library_, doc_->selection);  // warm its sliders' drag programs
  if (specialiser_->frame(*renderer_, doc_->graph(), library_, glfwGetTime())) {
    write_params();
    push_camera();
    push_animated_uniforms();
  }
  // Every edit goes through push_params, which leaves the fast constants behind when one moved.
  if (specialiser_->active() == editor::BakeSchedule::Program::Uniform && !moved_fast_constant().empty())
    ++stale_fast_frames_;
  // The render's frame on the part of the window the edge panels leave: a panel moved or
  // resized, or shown or hidden, starts the picture again.
  const auto frame = editor::frame_fractions(visible_viewport());
  const ImageFrame image{frame[0], frame[1], frame[2], frame[3]};
  if (!(image == picture_frame_)) {
    picture_frame_ = image;
    moving = true;
  }
  progressive_->frame({{fw, fh, moving, popup_open, job_turn && !moving, last_frame_seconds_}, glfwGetTime(), image});
  restart_ = false;
  report_loop_guards();
  if (show_previews_)
    previews_->update(doc_->graph(), doc_->library(), doc_->revision(),
                      !moving && !shot_ && !popup_open && progressive_->scale() >= 1.0);
  if (job_turn && !popup_open) step_screenshot(progressive_->budget());
}

void Viewer::report_loop_guards() {
  // The programs an edit swaps between (uniform, drag, baked) each hold their own flags: the
  // hits of one revision are gathered, so the message does not blink at a swap.
  std::vector<LoopGuardHit> hits =
      doc_->revision() == loop_guard_revision_ ? loop_guard_hits_ : std::vector<LoopGuardHit>{};
  for (const LoopGuardHit& hit : renderer_->loop_guard_hits())
    if (std::find(hits.begin(), hits.end(), hit) == hits.end()) hits.push_back(hit);
  loop_guard_revision_ = doc_->revision();
  if (hits == loop_guard_hits_) return;
  loop_guard_hits_ = std::move(hits);
  std::vector<Diagnostic> problems;
  for (const LoopGuardHit& hit : loop_guard_hits_) {
    Diagnostic d;
    d.file = doc_->path().string();
    d.node_id = hit.node_id;
    d.message = loop_guard_message(hit);
    problems.push_back(std::move(d));
  }
  problems_.set("loop guard", problems);
  node_errors_ = problems_.by_node();
  if (!problems.empty()) set_status(problems.front().to_string(), true);
}

void Viewer::write_window_screenshot(const fs::path& path) {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  std::vector<float> rows(static_cast<size_t>(w) * h * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_FLOAT, rows.data());
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    std::copy_n(rows.data() + static_cast<size_t>(h - 1 - y) * w * 4, static_cast<size_t>(w) * 4, image.pixel(0, y));
  for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 1.0f;
  try {
    write_image(image, path, ImageFormat::Png, {serialize_graph_compact(doc_->graph()), std::string("fxplorer view")});
    set_status("window screenshot " + path.string(), false);
  } catch (const std::exception& e) {
    set_status(e.what(), true);
  }
}

// F12: a RenderJob with the graph embedded in the PNG, stepped a frame budget at a time so the
// UI stays live; it keeps the params it started with, whatever is edited meanwhile.
void Viewer::screenshot(const fs::path& path, int w, int h, int samples) {
  if (!has_shader_) return set_status("no image to save", true);
  if (shot_) return set_status("a screenshot is already rendering (Escape cancels it)", true);
  try {
    commit_camera();
    RenderSettings settings;
    settings.width = w;
    settings.height = h;
    settings.samples = samples;
    // Small tiles and a draw budget under the frame's: no draw holds a UI frame up for long.
    settings.tile_size = 128;
    settings.draw_budget = editor::kMinFrameBudget;
    // The resolve's own program: the scene's would compile again on the UI thread (RenderSettings::display).
    settings.display = generate_shader(doc_->graph(), library_, {Target::Display, false});
    auto job = std::make_unique<ScreenshotJob>();
    job->job = std::make_unique<RenderJob>(*renderer_, settings);
    job->path = path;
    job->graph_json = serialize_graph_compact(doc_->graph());
    job->started = Clock::now();
    shot_ = std::move(job);
    set_status("rendering " + path.string() + " (" + std::to_string(w) + "x" + std::to_string(h) + ", " +
                   std::to_string(samples) + " samples)",
               false);
  } catch (const std::exception& e) {
    set_status(std::string("screenshot failed: ") + e.what(), true);
  }
  update_title();
}

void Viewer::step_screenshot(double budget_seconds) {
  const auto t0 = Clock::now();
  try {
    ++shot_->frames;
    ++shot_frames_total_;
    const bool done = shot_->job->step(budget_seconds);
    progressive_->add_work(seconds_since(t0));
    if (!done) return;
    // The file is encoded and written off the UI thread (a 1920x1080 PNG takes a good part of a
    // second); poll_screenshot_write reports it.
    auto image = std::make_shared<const Image>(shot_->job->take_image());
    auto format = image_format_from_path(shot_->path).value_or(ImageFormat::Png);
    shot_write_message_ = "saved " + shot_->path.string() + " (" + std::to_string(image->width) + "x" +
                          std::to_string(image->height) + ", " +
                          std::to_string(seconds_since(shot_->started)).substr(0, 4) + " s, " +
                          std::to_string(shot_->frames) + " UI frames meanwhile)";
    shot_write_ = std::async(std::launch::async, [image, path = shot_->path, format, json = shot_->graph_json] {
      write_image(*image, path, format, {json, std::string("fxplorer view")});
    });
  } catch (const std::exception& e) {
    set_status(std::string("screenshot failed: ") + e.what(), true);
  }
  shot_.reset();
  update_title();
}

void Viewer::poll_screenshot_write() {
  if (!shot_write_.valid() || shot_write_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  try {
    shot_write_.get();
    set_status(shot_write_message_, false);
  } catch (const std::exception& e) {
    set_status(std::string("screenshot failed: ") + e.what(), true);
  }
}

void Viewer::cancel_screenshot() {
  if (!shot_) return;
  shot_->job->cancel();
  set_status("screenshot cancelled: " + shot_->path.string() + " not written", false);
  shot_.reset();
}

void Viewer::draw_screenshot_progress() {
  if (!shot_) return;
  const RenderProgress p = shot_->job->progress();
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos({display.x * 0.5f, display.y - 40.0f}, ImGuiCond_Always, {0.5f, 1.0f});
  ImGui::SetNextWindowBgAlpha(0.9f);
  if (ImGui::Begin(
          "Screenshot job", nullptr,
          ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    const float fraction =
        p.passes_total > 0 ? static_cast<float>(p.passes_done) / static_cast<float>(p.passes_total) : 0.0f;
    const std::string label = "tile " + std::to_string(std::min(p.tile + 1, p.tiles)) + "/" + std::to_string(p.tiles);
    ImGui::Text("Rendering %s", shot_->path.filename().string().c_str());
    ImGui::ProgressBar(fraction, {320.0f, 0.0f}, label.c_str());
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) cancel_screenshot();
  }
  ImGui::End();
  const bool popup_open = ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
  if (shot_ && !popup_open && !ImGui::GetIO().WantTextInput && ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false))
    cancel_screenshot();
}

void Viewer::export_shader(const fs::path& path, Target target, bool bake) {
  try {
    commit_camera();
    GeneratedShader s = generate_shader(doc_->graph(), library_, {target, bake});
    ValidationResult checked = validate_generated(s);
    if (!checked.ok)
      throw std::runtime_error("glslang: " + (checked.errors.empty() ? checked.log : checked.errors.front().message));
    write_file_atomically(path, s.source);
    set_status("exported " + path.string(), false);
  } catch (const InputError& e) {
    set_status(e.diagnostics().empty() ? e.what() : e.diagnostics().front().to_string(), true);
  } catch (const std::exception& e) {
    set_status(std::string("export failed: ") + e.what(), true);
  }
  update_title();
}

}  // namespace fx::viewer
