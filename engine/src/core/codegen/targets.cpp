// SPDX-License-Identifier: MIT
// The table of codegen targets (fx/codegen_targets.h). Each row is everything that differs
// between targets: the emitter writes version, interface, params, used prelude, nodes, entry.
#include "fx/codegen_targets.h"

#include <array>
#include <stdexcept>

namespace fx {

namespace {

constexpr std::string_view kRendererInterface = R"(// ---- renderer interface (see docs/architecture.md)
uniform vec2 fx_resolution;  // full image size in pixels
uniform vec2 fx_offset;      // tile origin in the image + sub-pixel jitter
uniform float fx_time;       // seconds, for animated params
uniform int fx_frame;        // sample index
uniform int fx_mode;         // 0: trace one sample; 1: resolve the accumulated mean; 2: cone pre-pass; 3: stats; 4: AOVs
uniform sampler2D fx_accum;  // sum of samples, alpha = count (mode 1)
uniform int fx_cone_block;   // side of the pre-pass's pixel blocks; 0: no pre-pass (mode 0 and 3)
uniform sampler2D fx_cone;   // the pre-pass's start per block of the tile: distance, steps
layout(location = 0) out vec4 fx_out;
layout(location = 1) out vec4 fx_out1;  // mode 0: the sample squared, its luminance squared (adaptive sampling)
layout(location = 2) out vec4 fx_out2;  // mode 4: the AOVs in fx_out, fx_out1, fx_out2 (fx_aov0..2)
)";

constexpr std::string_view kRendererEntry = R"(// ---- entry point
void main() {
  if (fx_mode == 1) {
    vec4 sum = texelFetch(fx_accum, ivec2(gl_FragCoord.xy), 0);
    fx_out = vec4(fx_display(sum.rgb / max(sum.a, 1.0)), 1.0);
    return;
  }
  if (fx_mode == 2) {  // one texel per block; fx_offset is the tile origin
    float block = float(fx_cone_block);
    fx_out = vec4(fx_cone_pass(floor(gl_FragCoord.xy) * block + fx_offset, block, fx_resolution), 0.0, 1.0);
    return;
  }
  if (fx_cone_block > 0) {
    vec2 start = texelFetch(fx_cone, ivec2(gl_FragCoord.xy) / fx_cone_block, 0).xy;
    fx_cone_t = start.x;
    fx_cone_n = start.y;
  }
  fx_aov_on = fx_mode == 4;
  vec3 col = fx_render_pixel(gl_FragCoord.xy + fx_offset, fx_resolution);
  if (fx_aov_on) {
    fx_out = fx_aov0;
    fx_out1 = fx_aov1;
    fx_out2 = fx_aov2;
    return;
  }
  // Stats: camera-ray steps (the cone's included), shadow-ray steps, steps the cone saved, flags.
  fx_out = fx_mode == 3 ? vec4(fx_stat_steps, fx_stat_shadow_steps, fx_stat_saved, fx_stat_flags) : vec4(col, 1.0);
  // Summed beside the samples when the renderer binds a second target: each pixel's variance.
  float lum = dot(col, vec3(0.2126, 0.7152, 0.0722));
  fx_out1 = vec4(col * col, lum * lum);
}
)";

constexpr std::string_view kShadertoyInterface =
    R"(// Shadertoy provides iTime, iFrame, iResolution; the renderer's names map onto them.
#define fx_time iTime
#define fx_frame iFrame
)";

constexpr std::string_view kShadertoyEntry = R"(// ---- entry point
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  fragColor = vec4(fx_display(fx_render_pixel(fragCoord, iResolution.xy)), 1.0);
}
)";

constexpr std::string_view kFieldInterface = R"(// ---- field sampler interface (fxplorer mesh, see fx/mesh.h)
uniform float fx_time;           // seconds, for animated params
uniform int fx_frame;            // always 0
uniform int fx_field_mode;       // 0: distance at the grid points of one slice; 1: normal, albedo at points; 2: bound
uniform vec3 fx_field_origin;    // the grid's first point
uniform vec3 fx_field_step;      // grid spacing per axis
uniform float fx_field_z;        // slice index (mode 0)
uniform float fx_field_h;        // normal difference step (mode 1)
uniform int fx_field_colors;     // mode 1: also write the albedo
uniform sampler2D fx_field_points;  // mode 1: one point per texel, xyz
layout(location = 0) out vec4 fx_out;
layout(location = 1) out vec4 fx_out_albedo;
)";

constexpr std::string_view kFieldEntry = R"(// ---- entry point
void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  if (fx_field_mode == 0) {
    vec3 p = fx_field_origin + fx_field_step * vec3(vec2(texel), fx_field_z);
    fx_out = vec4(fx_scene(p).d, 0.0, 0.0, 1.0);
    fx_out_albedo = vec4(0.0);
    return;
  }
  if (fx_field_mode == 2) {  // the scene's bound, as the renderer clips to it
    fx_out = fx_scene_bound();
    fx_out_albedo = vec4(0.0);
    return;
  }
  vec3 p = texelFetch(fx_field_points, texel, 0).xyz;
  vec3 n = fx_normal(p, fx_field_h);
  fx_out = vec4(n, 1.0);
  fx_out_albedo = fx_field_colors != 0 ? vec4(fx_albedo_at(p, n), 1.0) : vec4(0.0);
}
)";

// The points come in a texture: a uniform array that large would crowd the scene's uniforms.
constexpr std::string_view kProbeInterface =
    R"(// ---- distance probe interface (the viewer's fly speed and F framing, see fx/distance_probe.h)
uniform float fx_time;             // seconds, for animated params
uniform int fx_frame;              // always 0
uniform sampler2D fx_probe_points;  // one point per texel of a one-row texture, xyz
layout(location = 0) out vec4 fx_out;
)";

constexpr std::string_view kProbeEntry = R"(// ---- entry point
void main() {
  vec3 p = texelFetch(fx_probe_points, ivec2(int(gl_FragCoord.x), 0), 0).xyz;
  fx_out = vec4(fx_scene(p).d, 0.0, 0.0, 1.0);
}
)";

// WebGL2 (the page fxplorer export writes, editor/web/page_template.html). Float blending is an
// extension there (EXT_float_blend), so instead of the glsl target's additive blend the page
// ping-pongs two targets and mode 0 writes the running mean: with a sum, a half-float target would
// lose precision after a few hundred samples; a mean stays in range for every target format.
constexpr std::string_view kWebInterface = R"(precision highp float;
precision highp int;
// ---- WebGL2 page interface (fxplorer export, editor/web/page_template.html)
uniform vec2 fx_resolution;  // canvas size in pixels
uniform vec2 fx_offset;      // sub-pixel jitter of this sample
uniform float fx_time;       // seconds, for animated params
uniform int fx_frame;        // sample index: samples already in fx_accum
uniform int fx_mode;         // 0: mean of linear samples; 1: display it; 2: mean of displayed samples (8-bit); 3: copy
uniform highp sampler2D fx_accum;  // the running mean so far (the other ping-pong target)
layout(location = 0) out vec4 fx_out;
)";

constexpr std::string_view kWebEntry = R"(// ---- entry point
void main() {
  vec3 mean = texelFetch(fx_accum, ivec2(gl_FragCoord.xy), 0).rgb;
  if (fx_mode == 1) {
    fx_out = vec4(fx_display(mean), 1.0);
    return;
  }
  if (fx_mode == 3) {
    fx_out = vec4(mean, 1.0);
    return;
  }
  vec3 c = fx_render_pixel(gl_FragCoord.xy + fx_offset, fx_resolution);
  if (fx_mode == 2) c = fx_display(c);  // an 8-bit target cannot hold linear colour above 1
  // The first sample replaces whatever the target held (a NaN there would survive mix's 0 weight).
  fx_out = vec4(fx_frame == 0 ? c : mix(mean, c, 1.0 / float(fx_frame + 1)), 1.0);
}
)";

// The viewer's resolve (Renderer::set_display_shader): mode 1 of the glsl targets as a program of
// its own. On a CPU rasteriser (llvmpipe) a branch is masked, never skipped, so the glsl
// program's mode 1 also ran one masked pass of every loop of the march: 70-200 ms to resolve
// 960x540, where this takes a few (docs/PERFORMANCE.md).
constexpr std::string_view kDisplayInterface = R"(// ---- display interface (the viewer's resolve, see fx/renderer.h)
uniform float fx_time;       // seconds, for animated params
uniform sampler2D fx_accum;  // sum of samples, alpha = count
layout(location = 0) out vec4 fx_out;
)";

constexpr std::string_view kDisplayEntry = R"(// ---- entry point
void main() {
  vec4 sum = texelFetch(fx_accum, ivec2(gl_FragCoord.xy), 0);
  fx_out = vec4(fx_display(sum.rgb / max(sum.a, 1.0)), 1.0);
}
)";

constexpr std::string_view kCore450 = "#version 450 core";

// Rows in enum order (target_info indexes by it).
constexpr std::array kTargets{
    TargetInfo{Target::Glsl, "glsl", "GL 4.5 core, params as uniforms, the renderer's accumulation main()",
               GlslDialect::Desktop450, false, true, kCore450, kRendererInterface, kRendererEntry},
    TargetInfo{Target::Shadertoy, "shadertoy", "a Shadertoy mainImage, every param and the camera baked",
               GlslDialect::ShadertoyEs300, true, true, "", kShadertoyInterface, kShadertoyEntry},
    TargetInfo{Target::Field, "field", "GL 4.5 core field sampler of fxplorer mesh (distance, normal, albedo)",
               GlslDialect::Desktop450, false, false, kCore450, kFieldInterface, kFieldEntry},
    TargetInfo{Target::Probe, "probe", "GL 4.5 core distance probe of the viewer (distance at listed points)",
               GlslDialect::Desktop450, false, false, kCore450, kProbeInterface, kProbeEntry},
    TargetInfo{Target::GlslBaked, "glsl-baked",
               "the glsl target with params baked but the camera and animated params uniforms (viewer)",
               GlslDialect::Desktop450, true, false, kCore450, kRendererInterface, kRendererEntry, true},
    TargetInfo{Target::GlslLive, "glsl-live",
               "the glsl target with enum params constants, the rest uniforms (the viewer while params move)",
               GlslDialect::Desktop450, false, false, kCore450, kRendererInterface, kRendererEntry, false, true},
    TargetInfo{Target::Web, "webgl2", "GLSL ES 3.00 for WebGL2 (fxplorer export), params and camera as uniforms",
               GlslDialect::Es300, false, true, "#version 300 es", kWebInterface, kWebEntry},
    TargetInfo{Target::Display, "display",
               "GL 4.5 core display transform of an accumulated mean alone (the viewer's resolve)",
               GlslDialect::Desktop450, false, false, kCore450, kDisplayInterface, kDisplayEntry},
};

constexpr bool rows_in_enum_order() {
  for (size_t i = 0; i < kTargets.size(); ++i)
    if (static_cast<size_t>(kTargets[i].target) != i) return false;
  return true;
}
static_assert(rows_in_enum_order(), "kTargets rows must follow the Target enum");

}  // namespace

std::span<const TargetInfo> codegen_targets() { return kTargets; }

const TargetInfo& target_info(Target target) {
  const auto i = static_cast<size_t>(target);
  if (i >= kTargets.size()) throw std::out_of_range("no codegen target " + std::to_string(i));
  return kTargets[i];
}

const TargetInfo* find_target(std::string_view name) {
  for (const TargetInfo& t : kTargets)
    if (t.name == name) return &t;
  return nullptr;
}

std::string target_names(bool exported_only) {
  std::string out;
  for (const TargetInfo& t : kTargets) {
    if (exported_only && !t.exported) continue;
    if (!out.empty()) out += ", ";
    out += t.name;
  }
  return out;
}

}  // namespace fx
