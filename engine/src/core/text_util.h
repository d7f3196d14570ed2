// SPDX-License-Identifier: MIT
#pragma once
// Small text helpers shared by the loader, the node library and the generator.
#include <string>
#include <string_view>
#include <vector>

namespace fx {

// The candidate closest to `name` by edit distance, or "" when none is a plausible typo. Linear
// in the candidates: names longer than any real one get no hint, and the distance is computed
// only within the band that could still beat the best so far.
std::string nearest_name(std::string_view name, const std::vector<std::string>& candidates);

// "a, b or c".
std::string join_choices(const std::vector<std::string>& items, std::string_view last_sep = " or ");

// A float literal valid in both GLSL 4.50 and GLSL ES 3.00 ("8.0", "0.0005", "1e-07").
std::string glsl_float(double v);

// `text` cut to at most `max_bytes` at a UTF-8 character boundary, "..." marking a cut: user
// text quoted in a message stays short and valid UTF-8.
std::string shorten(std::string_view text, size_t max_bytes);

}  // namespace fx
