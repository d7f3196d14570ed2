// SPDX-License-Identifier: MIT
#pragma once
// The code generator's targets, one row each in one table (engine/src/core/codegen/targets.cpp): the
// name, the GLSL dialect glslang validates it as, the interface it declares (renderer or sampler
// uniforms, mode switches, outputs), whether it bakes every param, and its entry point. The
// emitter, `fxplorer compile --target`, `fxplorer check`, the validator and the viewer's export
// combo all read this table, so a new target is one row plus its enum value (docs/architecture.md,
// "How to add a target").
#include <span>
#include <string>
#include <string_view>

namespace fx {

// The output node's params that the viewer's camera moves every frame (orbit, fly, zoom) and
// sets itself: camera_position and camera_target. Every other param, camera_up and fov
// included, is an ordinary one (baked, edited, pushed like the rest).
inline bool is_moving_camera_param(std::string_view name) {
  return name == "camera_position" || name == "camera_target";
}

enum class Target {
  Glsl,       // #version 450 core, params as uniforms u_<node>_<param>, accumulation main()
  Shadertoy,  // mainImage(out vec4, in vec2) with everything baked; GLSL ES 3.00 compatible
  Field,      // #version 450 core field sampler for meshing (fx/mesh.h): mode 0 writes fx_scene(p).d
              // at the grid points of one slice, mode 1 the normal (and albedo) at listed points
  Probe,      // #version 450 core distance probe for the viewer (fx/distance_probe.h): fx_scene(p).d
              // at the points of a one-row texture
  GlslBaked,  // the Glsl contract with params baked except the camera and animated ones: the
              // viewer's specialised program once the graph is still (editor/viewer/program_specialiser.h)
  GlslLive,   // the Glsl contract with enum params constants, the rest uniforms: the viewer's
              // program while params move (a drag sets uniforms; a combo change regenerates)
  Web,        // #version 300 es for WebGL2 (fxplorer export's page): params and camera as uniforms,
              // a running mean accumulated by ping-pong (modes as the glsl target's, editor/web/)
  Display,    // #version 450 core: the display transform of the accumulated mean alone (the glsl
              // targets' mode 1 without the scene), which the viewer's progressive path resolves with
};

// How glslang checks a target's source.
enum class GlslDialect {
  Desktop450,      // the source carries its own #version 450 core
  ShadertoyEs300,  // a Shadertoy body, wrapped the way Shadertoy wraps it (#version 300 es)
  Es300            // the source carries its own #version 300 es (WebGL2): uniforms take no initialiser
};

struct TargetInfo {
  Target target;
  std::string_view name;     // `compile --target NAME`, the generated header comment
  std::string_view summary;  // one line for --help and the viewer's export combo
  GlslDialect dialect;
  bool bakes;                // every param a constant, whatever CodegenOptions::bake says
  bool exported;             // offered for export (viewer) and checked by `fxplorer check`
  std::string_view version;  // the first line ("#version 450 core"), empty for a bare body
  // Generator-written lines before the params: the uniforms and outputs the caller sets and reads.
  std::string_view interface;
  // The entry point, written after every node's code. The prelude fragments and the output
  // node's functions it does not reach (directly or through the nodes) are left out.
  std::string_view entry;
  // With `bakes`: the output node's moving camera (is_moving_camera_param) stays uniforms, so an
  // orbit moves the baked program without a recompile (last, with a default, so rows without it
  // need not say it).
  bool camera_uniform = false;
  // Without `bakes`: enum params are constants all the same. They pick code paths, and a CPU
  // rasteriser (llvmpipe) runs both sides of a branch on a uniform; a choice is never dragged.
  // So are params at one of their fast values (CodegenOptions::fast_values).
  bool enums_baked = false;
};

// Every target, in the order the CLI lists them.
std::span<const TargetInfo> codegen_targets();
const TargetInfo& target_info(Target target);
// nullptr when no target has that name.
const TargetInfo* find_target(std::string_view name);
// "glsl, shadertoy, ..." (exported_only: those with `exported`), for messages and help.
std::string target_names(bool exported_only = false);

}  // namespace fx
