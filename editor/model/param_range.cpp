// SPDX-License-Identifier: MIT
// Soft slider ranges from metadata or from the default's magnitude.
#include "model/param_range.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace fx::editor {

namespace {
constexpr double kHugeSpan = 1000.0;  // wider than this, a full-range slider is useless

double default_magnitude(const ParamDef& def) {
  if (const double* d = std::get_if<double>(&def.default_value)) return std::abs(*d);
  return 0.0;
}
}  // namespace

std::optional<SliderRange> slider_range(const ParamDef& def, double current) {
  if (!def.has_range && !def.has_soft_range) return std::nullopt;
  SliderRange r;
  r.logarithmic = def.logarithmic;
  if (def.has_soft_range) {
    r.lo = def.soft_min, r.hi = def.soft_max, r.soft = true;
  } else if (def.max - def.min > kHugeSpan) {
    // Ten times the default's size (at least 10), on the side(s) the hard range allows.
    const double extent = 10.0 * std::max({1.0, default_magnitude(def), std::abs(current)});
    r.lo = std::max(def.min, -extent), r.hi = std::min(def.max, extent), r.soft = true;
  } else {
    r.lo = def.min, r.hi = def.max;
  }
  r.lo = std::min(r.lo, current), r.hi = std::max(r.hi, current);
  return r;
}

double clamp_to_hard_range(const ParamDef& def, double value) {
  return def.has_range ? std::clamp(value, def.min, def.max) : value;
}

namespace {
double shortest_decimal(float value) {
  if (!std::isfinite(value)) return value;
  char text[32];
  const auto written = std::to_chars(text, text + sizeof text, value);  // shortest round-trip form
  double shortest = value;
  std::from_chars(text, written.ptr, shortest);
  return shortest;
}
}  // namespace

double edited_float(float edited, double before) {
  return static_cast<float>(before) == edited ? before : shortest_decimal(edited);
}

}  // namespace fx::editor
