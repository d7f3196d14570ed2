// SPDX-License-Identifier: MIT
#pragma once
// The properties each fuzz harness checks on one input, shared by the libFuzzer harnesses
// (tests/fuzz/fuzz_*.cpp) and by the regression test that replays tests/fuzz/regressions/ in the
// normal build. Each check returns normally on input that is handled well: accepted, or refused
// with the error its API promises. Anything else escapes as an exception (a FuzzFinding when a
// property is broken), which libFuzzer reports as a crash and GoogleTest as a failure.
#include <stdexcept>
#include <string>
#include <string_view>

#include "fx/codegen.h"
#include "fx/glsl_validator.h"

namespace fx::fuzz {

// Every shader a graph becomes, and the dialect glslang checks it as.
struct ShaderVariant {
  Target target;
  bool bake;
  GlslDialect dialect;
  const char* name;
};
inline constexpr ShaderVariant kShaderVariants[] = {
    {Target::Glsl, false, GlslDialect::Desktop450, "glsl"},
    {Target::Glsl, true, GlslDialect::Desktop450, "glsl --bake"},
    {Target::Field, false, GlslDialect::Desktop450, "field"},
    {Target::Shadertoy, true, GlslDialect::ShadertoyEs300, "shadertoy"},
    {Target::Web, false, GlslDialect::Es300, "webgl2"},
};

// A broken property (not a crash): e.g. a graph the loader accepts that glslang refuses.
class FuzzFinding : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// Graph file text: the loader refuses it with InputError only; a graph it accepts saves and
// reloads to the same bytes, generates for every target (or is refused with InputError), and
// glslang accepts every generated shader.
void check_graph_text(std::string_view text);

// One node file's text: parse_node_file refuses it with InputError only.
void check_node_file_text(std::string_view text);

// Clipboard text pasted into a document holding a small valid graph: the paste is refused with
// std::invalid_argument or InputError only, leaving the graph unchanged; a paste that succeeds
// leaves a graph that validates, saves and reloads, and undo restores the graph before it.
void check_paste_text(std::string_view text);

// Arbitrary bytes as an image file that `render`/`extract` would read a graph from: reading the
// embedded graph fails with std::runtime_error only; the loader refuses an embedded graph with
// InputError only.
void check_image_bytes(std::string_view bytes);

// A group file's text as a library node (NodeLibrary::add_group_files, as a node folder loads
// it): loading throws nothing; a group it accepts saves and reloads to the same content hash, and
// a graph using it by name (its required inputs fed) flattens and generates or is refused with
// InputError, and glslang accepts the shader; a plain graph with a sphere still generates or is
// refused with InputError (the file may replace a built-in, never hang or crash the others).
void check_group_file_text(std::string_view text);

// The harness names (the folders under tests/fuzz/corpus and tests/fuzz/regressions).
inline constexpr const char* kHarnessNames[] = {"graph", "node_file", "paste", "image", "group"};
// Runs the check of the named harness.
void check_by_harness(std::string_view harness, std::string_view input);

}  // namespace fx::fuzz
