// SPDX-License-Identifier: MIT
#pragma once
// How a sample pass is cut into draws: rectangles of a target, drawn a piece at a time, with the
// piece side adapted to a per-draw time budget. No GL here: the renderer times the draws and
// reports them. Splitting never changes a pixel (gl_FragCoord + fx_offset make each independent)
// and each pixel still receives its samples in order, so the sums are the same bits.
#include <deque>
#include <vector>

#include "fx/renderer.h"

namespace fx::gl {

// One rectangle of a target, in GL window coordinates (origin bottom left).
struct Tile {
  int x = 0, y = 0, width = 0, height = 0;
  long long pixels() const { return static_cast<long long>(width) * height; }
};

// Tiles of at most side x side covering `area`, from its top row down, so a partial result (or a
// progress display) fills in reading order.
std::vector<Tile> make_tiles(const Tile& area, int side);

// What remains of one pass over an area.
class PassPieces {
 public:
  void start(const Tile& area, int side);
  bool empty() const { return pieces_.empty(); }
  const Tile& front() const { return pieces_.front(); }
  void pop_front() { pieces_.pop_front(); }
  void clear() { pieces_.clear(); }
  // Re-cuts what is left into pieces of at most `side` (after the budget shrank it).
  void resplit(int side);
  long long remaining_pixels() const;

 private:
  std::deque<Tile> pieces_;
};

// The piece side: halved after a draw over the budget; with `may_grow`, doubled after a whole
// pass whose every draw was far under it (the viewer, whose scenes change cost as the camera
// moves; growing on one cheap draw would let the next piece, on costlier pixels, run far over).
// A final render never grows back, so once a draw has been cut to fit, none after it runs over.
class DrawSizer {
 public:
  // Starts at `start_side`; grows (with `may_grow`) up to `max_side`.
  DrawSizer(double budget_seconds, int start_side, int max_side, bool may_grow);
  int side() const { return side_; }
  double budget() const { return budget_; }
  void set_budget(double seconds) { budget_ = seconds; }  // the side learnt so far stays
  // Records a timed draw of `piece`; returns true when the side shrank.
  bool record(const Tile& piece, double seconds);
  // A draw that is no piece of the pass (the viewer's cone pre-pass): counted and timed in the
  // stats, not used to size pieces.
  void record_other(double seconds);
  void pass_done();  // grows the side when every draw of the pass was far under the budget
  // The time a draw of `piece` should take, from the cost per pixel of the recent draws (0 before any).
  double predict(const Tile& piece) const { return seconds_per_pixel_ * static_cast<double>(piece.pixels()); }
  const DrawStats& stats() const { return stats_; }
  void count_recovery() { ++stats_.recoveries; }

 private:
  void set_side(int side);
  double budget_;
  int max_side_;
  bool may_grow_;
  int side_;
  double seconds_per_pixel_ = 0.0;
  double pass_slowest_ = 0.0;
  DrawStats stats_;
};

}  // namespace fx::gl
