// SPDX-License-Identifier: MIT
#pragma once
// What WebGL refuses in a shader glslang accepts as GLSL ES 3.00. Browsers compile WebGL shaders
// with ANGLE, which is stricter than the ES 3.00 specification in a few places; a page (or a
// Shadertoy paste) with one of these shows nothing but ANGLE's error. Measured in Debian's
// Chromium (ANGLE, SwiftShader): docs/web-export.md#what-webgl-refuses.
#include <string>
#include <vector>

#include "fx/glsl_validator.h"

namespace glslang {
class TShader;
}

namespace fx::webgl_rules {

// ANGLE's limits for WebGL contexts (libANGLE sets them for every WebGL shader).
inline constexpr int kMaxCallDepth = 256;           // main counts as one: "Call stack too deep"
inline constexpr int kMaxFunctionParameters = 255;  // "Function has too many parameters"
// "Expression too complex": ANGLE refuses a tree deeper than 256. glslang's tree depth
// (TIntermTraverser::getMaxDepth) for the same source matched ANGLE's at both edges measured:
// a sum nested 250 deep (depth 256) compiles and 251 (257) does not; ifs nested 126 deep (256)
// compile and 127 (258) do not.
inline constexpr int kMaxTreeDepth = 256;

// The WebGL-only problems of a parsed ES 3.00 shader, at their lines in the string glslang parsed
// (`line_offset` is subtracted, as for glslang's own errors). `log` is glslang's info log: ANGLE
// refuses names with "__" that glslang only warns about.
std::vector<ShaderMessage> check(glslang::TShader& shader, const std::string& log, int line_offset);

}  // namespace fx::webgl_rules
