// SPDX-License-Identifier: MIT
#include "gl/draw_scheduler.h"

#include <algorithm>

namespace fx::gl {

std::vector<Tile> make_tiles(const Tile& area, int side) {
  std::vector<Tile> tiles;
  for (int top = 0; top < area.height; top += side) {
    const int h = std::min(side, area.height - top);
    for (int x = 0; x < area.width; x += side) {
      tiles.push_back({area.x + x, area.y + area.height - top - h, std::min(side, area.width - x), h});
    }
  }
  return tiles;
}

void PassPieces::start(const Tile& area, int side) {
  const std::vector<Tile> tiles = make_tiles(area, side);
  pieces_.assign(tiles.begin(), tiles.end());
}

void PassPieces::resplit(int side) {
  std::deque<Tile> cut;
  for (const Tile& piece : pieces_)
    for (const Tile& t : make_tiles(piece, side)) cut.push_back(t);
  pieces_.swap(cut);
}

long long PassPieces::remaining_pixels() const {
  long long n = 0;
  for (const Tile& t : pieces_) n += t.pixels();
  return n;
}

DrawSizer::DrawSizer(double budget_seconds, int start_side, int max_side, bool may_grow)
    : budget_(budget_seconds),
      max_side_(std::max(1, max_side)),
      may_grow_(may_grow),
      side_(std::clamp(start_side, 1, max_side_)) {
  stats_.sides.push_back(side_);
}

void DrawSizer::record_other(double seconds) {
  ++stats_.draws;
  stats_.slowest_draw_seconds = std::max(stats_.slowest_draw_seconds, seconds);
}

bool DrawSizer::record(const Tile& piece, double seconds) {
  ++stats_.draws;
  const int piece_side = std::max(piece.width, piece.height);
  if (seconds > stats_.slowest_draw_seconds) {
    stats_.slowest_draw_seconds = seconds;
    stats_.slowest_draw_side = piece_side;
  }
  // A piece cut at the current side (not an edge remnant of an older one) tells the cost of the side.
  if (piece_side <= side_)
    stats_.slowest_at_final_side_seconds = std::max(stats_.slowest_at_final_side_seconds, seconds);
  const double per_pixel = seconds / static_cast<double>(std::max(1ll, piece.pixels()));
  seconds_per_pixel_ = seconds_per_pixel_ == 0.0 ? per_pixel : 0.5 * (seconds_per_pixel_ + per_pixel);
  pass_slowest_ = std::max(pass_slowest_, seconds);
  if (budget_ <= 0.0 || seconds <= budget_ || piece_side <= kMinDrawSide) return false;
  set_side(std::max(kMinDrawSide, std::min(side_, piece_side) / 2));
  stats_.slowest_at_final_side_seconds = 0.0;
  return true;
}

void DrawSizer::pass_done() {
  // Four times the area at an eighth of the budget: the doubled side should stay at half of it.
  if (may_grow_ && budget_ > 0.0 && pass_slowest_ < budget_ / 8.0 && side_ < max_side_)
    set_side(std::min(max_side_, side_ * 2));
  pass_slowest_ = 0.0;
}

void DrawSizer::set_side(int side) {
  side_ = side;
  if (std::find(stats_.sides.begin(), stats_.sides.end(), side_) == stats_.sides.end()) stats_.sides.push_back(side_);
}

}  // namespace fx::gl
