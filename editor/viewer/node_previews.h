// SPDX-License-Identifier: MIT
#pragma once
// Node thumbnails (View > Node previews): each previewable node's preview graph
// (model/node_preview.h) rendered small by a renderer of its own, a little per UI frame and only
// while the main view is idle, into GL textures cached by the preview's hash, so an edit
// re-renders only the nodes downstream of it and undo finds its thumbnails again.
#include <epoxy/gl.h>

#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "fx/graph.h"
#include "fx/node_library.h"
#include "fx/renderer.h"

namespace fx::viewer {

class NodePreviews {
 public:
  static constexpr int kWidth = 96, kHeight = 64;
  static constexpr double kStepBudget = 0.002;  // seconds of rendering per UI frame at most

  NodePreviews();  // a GL context must be current, as for Renderer
  ~NodePreviews();
  NodePreviews(const NodePreviews&) = delete;
  NodePreviews& operator=(const NodePreviews&) = delete;

  // Once per UI frame: finds the document's preview keys and, when `idle` (the main view still,
  // no F12 job, no popup), draws one step of the thumbnail that is missing. Leaves the bound
  // framebuffer and the viewport as they were.
  // The keys are found again only when `revision` (EditorDocument::revision: equal revisions,
  // equal graphs) differs from the last update's.
  void update(const Graph& graph, const NodeLibrary& library, long revision, bool idle);
  // Another document was opened: its revisions say nothing about the last one's.
  void document_replaced() { keyed_ = false; }
  // The node files were reloaded: every thumbnail is drawn again and failed ones are retried (a
  // fixed node file may build now; a changed one may draw differently under the same graph).
  void library_changed();
  // The node's finished thumbnail, 0 when there is none (yet).
  GLuint texture(const std::string& node_id) const;
  int rendered() const { return static_cast<int>(textures_.size()); }

 private:
  void start_next(const NodeLibrary& library);
  void finish();
  void drop_pending(std::uint64_t key);

  std::unique_ptr<Renderer> renderer_;
  std::map<std::string, std::uint64_t> node_keys_;  // the document's previewable nodes
  // Keys without a thumbnail and their graphs, in the document's node order (first drawn first).
  std::vector<std::pair<std::uint64_t, Graph>> pending_;
  std::map<std::uint64_t, GLuint> textures_;
  std::set<std::uint64_t> failed_;  // graphs that did not build (shown bare)
  std::unique_ptr<RenderJob> job_;
  std::uint64_t job_key_ = 0;
  long last_revision_ = 0;  // of the last update's graph
  bool keyed_ = false;      // node_keys_ hold last_revision_'s
};

}  // namespace fx::viewer
