// SPDX-License-Identifier: MIT
#include "viewer/library_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <iostream>

#include "fx/graph_io.h"
#include "thumbnail_render.h"

namespace fx::viewer {
namespace fs = std::filesystem;
using editor::LibraryEntry;
using editor::LibrarySection;

namespace {

constexpr int kW = editor::kThumbnailWidth, kH = editor::kThumbnailHeight;

const char* section_label(LibrarySection s) {
  switch (s) {
    case LibrarySection::Examples: return "Examples";
    case LibrarySection::MyGraphs: return "My graphs";
    case LibrarySection::Nodes: return "Nodes";
  }
  return "";
}

// `text` cut to at most `width` pixels of the current font, "..." marking the cut.
std::string clip_to(const std::string& text, float width) {
  if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
  std::string cut = text;
  while (!cut.empty() && ImGui::CalcTextSize((cut + "...").c_str()).x > width) cut.pop_back();
  return cut + "...";
}

// A name as two lines under its thumbnail, broken after the last '-' or '_' that fits (else where
// the width ends) and the rest clipped: "fig17-julia-" / "quaternion", so two long names that
// start alike stay apart.
std::string two_lines(const std::string& text, float width) {
  if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
  size_t fits = 0;
  while (fits < text.size() && ImGui::CalcTextSize(text.substr(0, fits + 1).c_str()).x <= width) ++fits;
  size_t cut = text.find_last_of("-_ ", fits ? fits - 1 : 0);
  if (cut == std::string::npos || cut == 0) cut = fits ? fits - 1 : 0;
  return text.substr(0, cut + 1) + "\n" + clip_to(text.substr(cut + 1), width);
}

}  // namespace

LibraryPanel::LibraryPanel(GLFWwindow* share)
    : cache_dir_(editor::thumbnail_cache_dir()), worker_(std::make_unique<ThumbnailWorker>(share)) {}

LibraryPanel::~LibraryPanel() {
  worker_.reset();  // waits for a thumbnail in flight
  for (const auto& [key, texture] : textures_) glDeleteTextures(1, &texture);
}

namespace {
// A folder the listing could not read (or a link loop in it): one line each on the viewer's log,
// as the CLI's node folders warn; the rest is listed.
void print_skipped(std::vector<Diagnostic>& skipped) {
  for (const Diagnostic& d : skipped) std::cerr << "warning: " << d.to_string() << '\n';
  skipped.clear();
}
}  // namespace

void LibraryPanel::list(const NodeLibrary& library, const std::vector<std::string>& recent,
                        const fs::path& examples_dir) {
  std::vector<Diagnostic> skipped;
  auto warn_skipped = [&] { print_skipped(skipped); };
  entries_.clear();
  if (!examples_dir.empty())
    entries_ = editor::list_graph_entries(examples_dir, LibrarySection::Examples, library, kW, kH, &skipped);
  warn_skipped();
  for (auto& e : editor::list_node_entries(library, kW, kH)) entries_.push_back(std::move(e));
  list_mine(library, recent);
  listed_ = true;
  // A changed library can change how a key's graph builds: failures are tried again.
  failed_.clear();
  not_cached_.clear();  // a thumbnail in flight still lands, under the key it was asked for
}

// My graphs alone, when the recent files change (an open, a save as).
void LibraryPanel::list_mine(const NodeLibrary& library, const std::vector<std::string>& recent) {
  std::vector<Diagnostic> skipped;
  auto warn_skipped = [&] { print_skipped(skipped); };
  std::erase_if(entries_, [](const LibraryEntry& e) { return e.section == LibrarySection::MyGraphs; });
  const fs::path mine = editor::user_graphs_dir();
  for (auto& e : editor::list_recent_entries(recent, mine, library, kW, kH)) entries_.push_back(std::move(e));
  if (!mine.empty())
    for (auto& e : editor::list_graph_entries(mine, LibrarySection::MyGraphs, library, kW, kH, &skipped))
      entries_.push_back(std::move(e));
  warn_skipped();
  listed_recent_ = recent;
  not_cached_.clear();  // a graph saved over may have a thumbnail now
}

std::optional<LibraryChoice> LibraryPanel::draw(const NodeLibrary& library, const std::vector<std::string>& recent,
                                                const fs::path& examples_dir, bool appearing) {
  if (!listed_) list(library, recent, examples_dir);
  else if (recent != listed_recent_) list_mine(library, recent);
  std::optional<LibraryChoice> choice;

  // Typing right after Ctrl+L lands in the search. The field takes the keyboard a frame or two
  // after the focus request, so until it is active the typed characters are moved into it here
  // (taken off ImGui's queue, so never counted twice); on the frame it activates, the select-all
  // of a focus by code is undone, so what comes next is appended to what came before.
  if (appearing) {  // each opening starts a new search, as the add menu does
    search_[0] = '\0';
    focus_frames_ = kFocusFrames;
    search_active_ = false;
  }
  if (focus_frames_ > 0 && !search_active_) {
    ImGuiIO& io = ImGui::GetIO();
    size_t len = std::strlen(search_);
    for (ImWchar c : io.InputQueueCharacters)
      if (c >= ' ' && c < 127 && len + 1 < sizeof search_) search_[len++] = static_cast<char>(c);
    search_[len] = '\0';
    io.InputQueueCharacters.resize(0);
    ImGui::SetKeyboardFocusHere();
    --focus_frames_;
    deselect_ = true;
  }
  ImGui::SetNextItemWidth(-1);
  ImGui::InputTextWithHint(
      "##library_search", "search names, docs, categories", search_, sizeof search_, ImGuiInputTextFlags_CallbackAlways,
      [](ImGuiInputTextCallbackData* data) {
        auto* self = static_cast<LibraryPanel*>(data->UserData);
        if (self->deselect_) {
          data->SelectionStart = data->SelectionEnd = data->CursorPos = data->BufTextLen;
          self->deselect_ = false;
        }
        return 0;
      },
      this);
  search_active_ = ImGui::IsItemActive();
  if (search_active_) focus_frames_ = 0;

  if (ImGui::BeginTabBar("##library_sections")) {
    for (LibrarySection s : {LibrarySection::Examples, LibrarySection::MyGraphs, LibrarySection::Nodes}) {
      const long count = std::count_if(entries_.begin(), entries_.end(), [&](const LibraryEntry& e) {
        return e.section == s && editor::entry_matches(e, search_);
      });
      const std::string label =
          std::string(section_label(s)) + " (" + std::to_string(count) + ")###" + section_label(s);
      if (ImGui::BeginTabItem(label.c_str())) {
        section_ = s;
        ImGui::EndTabItem();
      }
    }
    ImGui::EndTabBar();
  }

  shown_.clear();
  for (size_t i : editor::filter_entries(entries_, search_))
    if (entries_[i].section == section_) shown_.push_back(i);

  ImGui::BeginChild("##library_grid");
  const ImGuiStyle& style = ImGui::GetStyle();
  const float cell = kW + 2 * style.FramePadding.x + style.ItemSpacing.x;
  const int columns = std::max(1, static_cast<int>((ImGui::GetContentRegionAvail().x + style.ItemSpacing.x) / cell));
  if (shown_.empty()) {
    const std::string empty =
        section_ == LibrarySection::MyGraphs && search_[0] == '\0'
            ? "no graphs yet: recent files and " + editor::user_graphs_dir().string() + " show here"
            : std::string("nothing matches");
    ImGui::TextDisabled("%s", empty.c_str());
  }
  for (size_t n = 0; n < shown_.size(); ++n) {
    const LibraryEntry& e = entries_[shown_[n]];
    ImGui::PushID(static_cast<int>(shown_[n]));
    ImGui::BeginGroup();
    auto texture = textures_.find(e.key);
    bool clicked = false;
    if (texture != textures_.end()) {
      clicked = ImGui::ImageButton(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture->second)),
                                   {static_cast<float>(kW), static_cast<float>(kH)});
    } else {
      // The placeholder while the thumbnail renders (or in place of one that cannot).
      const bool broken = !e.error.empty() || failed_.count(e.key);
      clicked = ImGui::Button(broken ? "!" : "...", {kW + 2 * style.FramePadding.x, kH + 2 * style.FramePadding.y});
    }
    if (ImGui::IsItemHovered()) {
      std::string tip = e.node_type.empty() ? e.path.string() : e.node_type + " (" + e.category + ")";
      if (!e.doc.empty()) tip += "\n" + e.doc;
      if (!e.error.empty()) tip += "\n" + e.error;
      if (auto f = failed_.find(e.key); f != failed_.end()) tip += "\n" + f->second;
      ImGui::SetTooltip("%s", tip.substr(0, 1500).c_str());
    }
    const float text_w = kW + 2 * style.FramePadding.x;
    ImGui::TextUnformatted(two_lines(e.name, text_w).c_str());
    // The folder tells apart graphs of the same name (seed/ and pathtraced/ both hold fig17-...).
    if (!e.category.empty()) ImGui::TextDisabled("%s", clip_to(e.category, text_w).c_str());
    ImGui::EndGroup();
    ImGui::PopID();
    if (clicked) {
      choice.emplace();
      if (e.node_type.empty()) choice->open = e.path;
      else choice->add_node = e.node_type;
    }
    if ((n + 1) % columns != 0 && n + 1 < shown_.size()) ImGui::SameLine();
  }
  ImGui::EndChild();
  return choice;
}

void LibraryPanel::update(const NodeLibrary& library, bool idle) {
  GLint framebuffer = 0, viewport[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
  glGetIntegerv(GL_VIEWPORT, viewport);
  while (auto result = worker_->take()) receive(std::move(*result));  // an upload is cheap: at any time
  if (idle && listed_) {
    // First the cached files of what the grid shows, a few per frame; then one missing render.
    int reads = 0;
    const LibraryEntry* missing = nullptr;
    for (size_t i : shown_) {
      const LibraryEntry& e = entries_[i];
      if (e.key.empty() || textures_.count(e.key) || failed_.count(e.key)) continue;
      if (!not_cached_.count(e.key)) {
        if (reads++ == kCacheReadsPerFrame) break;
        if (auto image = cli::read_cached_thumbnail(editor::thumbnail_path(cache_dir_, e.key), kW, kH)) {
          textures_[e.key] = upload(*image);
          continue;
        }
        not_cached_.insert(e.key);
      }
      if (!missing) missing = &e;
    }
    if (missing && worker_->idle()) start(*missing, library);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(framebuffer));
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
}

void LibraryPanel::start(const LibraryEntry& entry, const NodeLibrary& library) {
  try {
    ThumbnailWorker::Request request;
    request.key = entry.key;
    request.shader = cli::thumbnail_shader(*entry.graph, library);
    request.settings = cli::thumbnail_settings(*entry.graph, library, kW, kH, cli::kThumbnailSamples);
    if (!cache_dir_.empty()) request.cache_file = editor::thumbnail_path(cache_dir_, entry.key);
    request.graph_json = serialize_graph_compact(*entry.graph);
    worker_->submit(std::move(request));
  } catch (const std::exception& e) {
    // A thumbnail that does not build is shown as "!" with the reason; the panel goes on.
    fail(entry.key, e.what());
  }
}

std::string LibraryPanel::report() const {
  const ThumbnailWorker::Counts& c = worker_->counts();
  const auto mean = [&](double total) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", c.final > 0 ? total / c.final : 0.0);
    return std::string(text);
  };
  return std::to_string(c.final) + " thumbnails rendered " + (c.on_worker ? "on the worker" : "between frames") +
         " (each shown first at one sample: " + std::to_string(c.first) + "), " + std::to_string(c.failed) +
         " failed, " + std::to_string(textures_.size()) + " shown; seconds each: compile " + mean(c.compile) +
         ", one sample " + mean(c.first_sample) + ", full " + mean(c.full);
}

// The one-sample picture first, then the full one in its place.
void LibraryPanel::receive(ThumbnailWorker::Result result) {
  if (!result.image) return fail(result.key, result.error);
  if (auto old = textures_.find(result.key); old != textures_.end()) glDeleteTextures(1, &old->second);
  textures_[result.key] = upload(*result.image);
}

void LibraryPanel::fail(const std::string& key, const std::string& why) {
  failed_[key] = why.substr(0, why.find('\n'));
}

GLuint LibraryPanel::upload(const Image& image) {
  GLuint texture = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &texture);
  glTextureStorage2D(texture, 1, GL_RGBA8, image.width, image.height);
  glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  // Row 0 is the top, as ImGui's (0, 0) texture corner is.
  glTextureSubImage2D(texture, 0, 0, 0, image.width, image.height, GL_RGBA, GL_FLOAT, image.rgba.data());
  return texture;
}

}  // namespace fx::viewer
