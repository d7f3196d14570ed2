// SPDX-License-Identifier: MIT
#include "text_util.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fx {

namespace {

// Longer names get no "did you mean": every node, param and port name is at most 64 characters
// (identifier-safe), so a plausible typo of one is not much longer.
constexpr size_t kMaxHintLength = 96;

// The edit distance of a and b when it is at most `limit`, otherwise limit + 1. Only cells within
// `limit` of the diagonal can stay within the limit, so the work is |a| * (2 * limit + 1).
size_t edit_distance_within(std::string_view a, std::string_view b, size_t limit) {
  if (a.size() > b.size()) std::swap(a, b);
  const size_t over = limit + 1;
  if (b.size() - a.size() > limit) return over;
  std::vector<size_t> prev(b.size() + 1, over), cur(b.size() + 1, over);
  for (size_t j = 0; j <= std::min(b.size(), limit); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    const size_t lo = i > limit ? i - limit : 0;
    const size_t hi = std::min(b.size(), i + limit);
    size_t row_min = over;
    if (lo > 0) cur[lo - 1] = over;  // left of the band: may hold a value from two rows up
    for (size_t j = lo; j <= hi; ++j) {
      size_t d = j == 0 ? i : std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      cur[j] = std::min(d, over);
      row_min = std::min(row_min, cur[j]);
    }
    if (row_min >= over) return over;
    std::swap(prev, cur);
  }
  return std::min(prev[b.size()], over);
}

}  // namespace

std::string nearest_name(std::string_view name, const std::vector<std::string>& candidates) {
  if (name.size() > kMaxHintLength) return "";
  // Only a plausible typo is worth suggesting; ties go to the first candidate.
  size_t best_distance = std::max<size_t>(2, name.size() / 3) + 1;
  std::string best;
  for (const auto& c : candidates) {
    if (c.size() > kMaxHintLength) continue;
    const size_t d = edit_distance_within(name, c, best_distance - 1);
    if (d < best_distance) {
      best_distance = d;
      best = c;
      if (d == 0) break;
    }
  }
  return best;
}

std::string join_choices(const std::vector<std::string>& items, std::string_view last_sep) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += (i + 1 == items.size()) ? std::string(last_sep) : ", ";
    out += items[i];
  }
  return out;
}

std::string glsl_float(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  std::string s = buffer;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string shorten(std::string_view text, size_t max_bytes) {
  if (text.size() <= max_bytes) return std::string(text);
  size_t cut = max_bytes;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;  // inside a character
  return std::string(text.substr(0, cut)) + "...";
}

}  // namespace fx
