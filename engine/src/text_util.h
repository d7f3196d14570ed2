#pragma once
// Small text helpers shared by the loader, the node library and the generator.
#include <string>
#include <string_view>
#include <vector>

namespace fx {

// The candidate closest to `name` by edit distance, or "" when none is a plausible typo.
std::string nearest_name(std::string_view name, const std::vector<std::string>& candidates);

// "a, b or c".
std::string join_choices(const std::vector<std::string>& items, std::string_view last_sep = " or ");

// A float literal valid in both GLSL 4.50 and GLSL ES 3.00 ("8.0", "0.0005", "1e-07").
std::string glsl_float(double v);

}  // namespace fx
