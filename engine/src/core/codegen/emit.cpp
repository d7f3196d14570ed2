// SPDX-License-Identifier: MIT
// The emit pass: writes the one fragment shader, recording which node produced each line.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string_view>

#include "code_guard.h"
#include "fx/code_node.h"
#include "fx/codegen_fragments.h"
#include "fx/codegen_passes.h"
#include "hoist.h"
#include "inline_nodes.h"
#include "text_util.h"
#include "tracks.h"

namespace fx::passes {

namespace {

using LineOrigin = GeneratedShader::LineOrigin;

class SourceWriter {
 public:
  void line(std::string_view text, const LineOrigin& origin = {}) {
    source_ += text;
    source_ += '\n';
    origins_.push_back(origin);
  }
  // Writes text line by line; the origin's line advances with it.
  void block(std::string_view text, LineOrigin origin) {
    size_t start = 0;
    while (start < text.size()) {
      size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      line(text.substr(start, end - start), origin);
      if (origin.line > 0) ++origin.line;
      start = end + 1;
    }
  }
  std::string take_source() { return std::move(source_); }
  std::vector<LineOrigin> take_origins() { return std::move(origins_); }

 private:
  std::string source_;
  std::vector<LineOrigin> origins_;
};

std::string glsl_type(ParamType t) {
  switch (t) {
    case ParamType::Float: return "float";
    case ParamType::Int:
    case ParamType::Enum: return "int";
    case ParamType::Bool: return "bool";
    case ParamType::Vec2: return "vec2";
    case ParamType::Vec3:
    case ParamType::Color: return "vec3";
    case ParamType::Vec4: return "vec4";
  }
  return "float";
}

// Validation keeps int params within 32 bits; the clamp keeps the conversion defined whatever
// an in-memory graph holds.
std::string glsl_int(double v) {
  if (std::isnan(v)) v = 0.0;
  return std::to_string(static_cast<long long>(std::clamp(v, -2147483648.0, 2147483647.0)));
}

std::string glsl_literal(ParamType t, const std::vector<double>& c) {
  switch (t) {
    case ParamType::Float: return glsl_float(c.at(0));
    case ParamType::Int:
    case ParamType::Enum: return glsl_int(c.at(0));
    case ParamType::Bool: return c.at(0) != 0.0 ? "true" : "false";
    default: {
      std::string s = glsl_type(t) + "(";
      for (size_t i = 0; i < c.size(); ++i) s += (i ? ", " : "") + glsl_float(c[i]);
      return s + ")";
    }
  }
}

// The signature of an instance function for each output type (see docs/node-format.md).
std::string instance_signature(PortType t, const std::string& fn) {
  switch (t) {
    case PortType::Sdf: return "Sdf " + fn + "(vec3 p)";
    case PortType::Fold: return "void " + fn + "(inout FoldState s)";
    case PortType::Color: return "vec3 " + fn + "(Surface s)";
    case PortType::Light: return "vec3 " + fn + "(Surface s, vec3 albedo)";
    case PortType::Effect: return "vec3 " + fn + "(vec3 col, Surface s)";
    case PortType::Float: return "float " + fn + "()";
    case PortType::Vec3: return "vec3 " + fn + "()";
    case PortType::None: return "";
  }
  return "";
}

// Graph text (the title) is allowed into the shader only as a comment of plain characters:
// no newline or backslash that could end the comment or continue it onto a code line.
std::string comment_safe(std::string_view text) {
  std::string out;
  for (char c : text) {
    bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                 std::string_view(" .,:;!?()'+-_&%=<>[]").find(c) != std::string_view::npos;
    out += plain ? c : '?';
  }
  return out.substr(0, 120);
}

void fnv1a(std::uint64_t& h, std::string_view text) {
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
}

// Each line of `source` in turn, a uniform's without its default value (what the program cache
// key leaves out): `at` is where the next line starts.
std::optional<std::string_view> next_structure_line(std::string_view source, size_t& at) {
  if (at >= source.size()) return std::nullopt;
  size_t end = source.find('\n', at);
  if (end == std::string_view::npos) end = source.size();
  std::string_view line = source.substr(at, end - at);
  if (line.starts_with("uniform ")) line = line.substr(0, line.find(" = "));
  at = end + 1;
  return line;
}

// The program cache key: FNV-1a of the source with the uniforms' default values left out, so
// that a param change (a uniform set at run time) never looks like a new program.
std::uint64_t structure_hash(std::string_view source) {
  std::uint64_t h = 1469598103934665603ull;
  size_t at = 0;
  while (auto line = next_structure_line(source, at)) {
    fnv1a(h, *line);
    fnv1a(h, "\n");
  }
  return h;
}

// A number in a comment: short ("0.5", "1e-06", "100").
std::string comment_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// The trailing comment of a param's line: its range, or its enum options by index.
std::string param_comment(const ParamDef& p) {
  if (p.type == ParamType::Enum) {
    std::string s;
    for (size_t k = 0; k < p.options.size(); ++k) s += (k ? ", " : "") + std::to_string(k) + " " + p.options[k];
    return s.empty() ? "" : "  // " + s;
  }
  if (p.has_range && p.type != ParamType::Bool) return "  // " + comment_number(p.min) + " .. " + comment_number(p.max);
  return "";
}

// The entry with fx_hoist() as the first statement of its function (every target's entry is one
// function whose body opens at its first brace).
std::string with_hoist_call(std::string entry) {
  const size_t brace = entry.find("{\n");
  if (brace == std::string::npos) throw std::logic_error("target entry without a function body");
  return entry.insert(brace + 2, "  fx_hoist();\n");
}

// A node's instance body (or its bound expression) with its placeholders replaced: $param by
// the uniform (or the value node's call, clamped to the param's range), @input by the feeding
// node's function, @input.bound by the feeding node's bound (codegen/bounds.cpp).
std::string substitute(const NodeDef& def, const std::string& text, const std::map<std::string, int>& feeds,
                       const std::vector<std::string>& names, int i) {
  std::string body;
  for (size_t k = 0; k < text.size(); ++k) {
    char sigil = text[k];
    if (sigil != '$' && sigil != '@') {
      body += sigil;
      continue;
    }
    size_t j = k + 1;
    while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
    std::string name = text.substr(k + 1, j - k - 1);
    k = j - 1;
    auto fed = feeds.find(name);
    if (sigil == '@' && text.compare(j, 6, ".bound") == 0) {
      k += 6;
      body += input_bound_glsl(*def.find_input(name), fed == feeds.end() ? nullptr : &names[fed->second]);
      continue;
    }
    if (sigil == '@') {
      const PortDef* port = def.find_input(name);
      if (fed != feeds.end()) body += "n_" + names[fed->second];
      else if (!port->default_function.empty()) body += port->default_function;
      else body += "fx_none_" + std::string(port_type_name(port->type));
      continue;
    }
    const ParamDef* p = def.find_param(name);
    if (sigil == '$' && !p) {  // a hoisted value (the node file's reader checked the name)
      body += hoist::global(names[i], name);
      continue;
    }
    if (fed == feeds.end()) {
      body += "u_" + names[i] + "_" + name;
    } else {
      std::string call = "n_" + names[fed->second] + "()";
      // A driven param keeps its range, as a set one does: node code may rely on it (a negative
      // Phong exponent made Inf pixels; found by tests/test_random_graphs.cpp).
      if (p->has_range && p->type != ParamType::Bool)
        call = "clamp(" + call + ", " + glsl_float(p->min) + ", " + glsl_float(p->max) + ")";
      if (p->type == ParamType::Int) body += "int(" + call + ")";
      else if (p->type == ParamType::Bool) body += "(" + call + " > 0.5)";
      else body += call;
    }
  }
  return body;
}

// A baked loop count the driver's compiler cannot see as a constant: fx_frame (the sample index;
// Shadertoy's iFrame) is never negative, so this is n, but only at run time. With a constant
// count LLVM unrolls a fold loop, and on llvmpipe the unrolled loop draws slower than the loop
// (docs/PERFORMANCE.md, round 5). Written before the node functions that call it.
constexpr std::string_view kLoopCount = "fx_loop_count";

// `body` (a node's substituted instance body) with each use of a baked loop count (`opaque`:
// the constants' names, u_<id>_<param>) wrapped in fx_loop_count(...). Done on the substituted
// text, identifier by identifier, so that substitute() stays as it is.
std::string opaque_loop_counts(const std::string& body, const std::set<std::string>& opaque) {
  if (opaque.empty()) return body;
  std::string out;
  for (size_t k = 0; k < body.size();) {
    const auto word = [&](size_t at) { return std::isalnum(static_cast<unsigned char>(body[at])) || body[at] == '_'; };
    if (!word(k)) {
      out += body[k++];
      continue;
    }
    size_t end = k;
    while (end < body.size() && word(end)) ++end;
    const std::string name = body.substr(k, end - k);
    if (opaque.count(name) && (k == 0 || body[k - 1] != '.')) out += std::string(kLoopCount) + "(" + name + ")";
    else out += name;
    k = end;
  }
  return out;
}

// One piece of the shader between the params and the entry point, in emission order. A fixed
// piece (a node's function) is one declaration, written whole if reached; a cut piece (a
// prelude file, a node type's library code, the output node's functions) is written with the
// declarations something reaches. (So the probe target carries no colour or light node.)
struct Piece {
  std::vector<std::pair<std::string, LineOrigin>> fixed;  // lines of a fixed piece, heading first
  bool cut = false;
  std::string heading;  // of a cut piece
  std::string text;
  LineOrigin origin;  // of the text's first line
  std::vector<Declaration> decls;
  std::vector<char> keep;
};

Piece cut_piece(std::string heading, std::string text, LineOrigin origin) {
  Piece piece;
  piece.cut = true;
  piece.heading = std::move(heading);
  piece.text = std::move(text);
  piece.origin = std::move(origin);
  piece.decls = split_declarations(piece.text);
  piece.keep.assign(piece.decls.size(), 0);
  return piece;
}

// A node's function: signature, the body indented, or one line when the body is one short line.
Piece node_lines(const std::string& heading, const std::string& signature, const OriginLines& lines,
                 const LineOrigin& origin) {
  Piece piece;
  // A code node's signature and braces are no line of its body.
  LineOrigin frame = origin;
  if (frame.code_body) frame.line = 0;
  piece.fixed.emplace_back(heading, frame);
  const auto blank = [](const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; };
  size_t first = 0;
  while (first < lines.size() && blank(lines[first].text)) ++first;
  if (lines.size() == first + 1) {
    std::string_view only = lines[first].text;
    only = only.substr(only.find_first_not_of(" \t"));
    if (signature.size() + only.size() + 5 <= 110) {
      piece.fixed.emplace_back(signature + " { " + std::string(only) + " }", lines[first].origin);
      return piece;
    }
  }
  piece.fixed.emplace_back(signature + " {", frame);
  for (const OriginLine& line : lines)
    piece.fixed.emplace_back(blank(line.text) ? std::string() : std::string(2 + line.indent, ' ') + line.text,
                             line.origin);
  piece.fixed.emplace_back("}", frame);
  return piece;
}

// A function of the given lines, kept when something calls it.
Piece function_piece(const std::string& function, std::vector<std::pair<std::string, LineOrigin>> lines) {
  Piece piece;
  piece.fixed = std::move(lines);
  Declaration decl;
  decl.names = {function};
  for (const auto& line : piece.fixed) collect_identifiers(line.first, decl.uses);
  piece.decls.push_back(std::move(decl));
  piece.keep.assign(1, 0);
  return piece;
}

Piece node_function(const std::string& heading, const std::string& function, const std::string& signature,
                    const OriginLines& body, const LineOrigin& origin) {
  Piece piece = node_lines(heading, signature, body, origin);
  Declaration decl;
  decl.names = {function};
  for (size_t k = 1; k < piece.fixed.size(); ++k) collect_identifiers(piece.fixed[k].first, decl.uses);
  piece.decls.push_back(std::move(decl));
  piece.keep.assign(1, 0);
  return piece;
}

Piece node_function(const std::string& heading, const std::string& function, const std::string& signature,
                    std::string_view body, const LineOrigin& origin) {
  return node_function(heading, function, signature, origin_lines(body, origin), origin);
}

// A one-line function (a node's scene bound, nb_<name>), kept when something calls it.
Piece one_line_function(const std::string& function, const std::string& line, const LineOrigin& origin) {
  return function_piece(function, {{line, origin}});
}

// Marks the declarations of the pieces that `roots` reach, directly or through what the
// kept declarations use in turn (every declaration of a name: a prototype and its definition).
void keep_reachable(std::vector<Piece>& pieces, std::set<std::string> roots) {
  std::map<std::string, std::vector<std::pair<size_t, size_t>>, std::less<>> declared_by;
  std::vector<std::string> work(roots.begin(), roots.end());
  for (size_t p = 0; p < pieces.size(); ++p)
    for (size_t d = 0; d < pieces[p].decls.size(); ++d) {
      const Declaration& decl = pieces[p].decls[d];
      for (const std::string& name : decl.names) declared_by[name].emplace_back(p, d);
      if (decl.always) {
        pieces[p].keep[d] = 1;
        work.insert(work.end(), decl.uses.begin(), decl.uses.end());
      }
    }
  std::set<std::string> seen;
  while (!work.empty()) {
    std::string name = std::move(work.back());
    work.pop_back();
    if (!seen.insert(name).second) continue;
    auto it = declared_by.find(name);
    if (it == declared_by.end()) continue;
    for (auto [p, d] : it->second) {
      if (pieces[p].keep[d]) continue;
      pieces[p].keep[d] = 1;
      const auto& uses = pieces[p].decls[d].uses;
      work.insert(work.end(), uses.begin(), uses.end());
    }
  }
}

void write_piece(SourceWriter& out, const Piece& piece) {
  if (!piece.cut) {
    if (piece.keep.empty() || piece.keep[0])
      for (const auto& [text, origin] : piece.fixed) out.line(text, origin);
    return;
  }
  if (std::find(piece.keep.begin(), piece.keep.end(), 1) == piece.keep.end()) return;
  std::vector<std::string_view> lines = split_lines(piece.text);
  out.line("");
  out.line(piece.heading, {piece.origin.node_id, piece.origin.file, 0});
  bool first = true;
  for (size_t d = 0; d < piece.decls.size(); ++d) {
    if (!piece.keep[d]) continue;
    const Declaration& decl = piece.decls[d];
    if (decl.blank_before && !first) out.line("");
    first = false;
    for (int k = 0; k < decl.line_count; ++k) {
      const size_t at = static_cast<size_t>(decl.first_line + k);
      LineOrigin origin = piece.origin;
      if (origin.line > 0) origin.line += static_cast<int>(at);
      out.line(at < lines.size() ? lines[at] : std::string_view(), origin);
    }
  }
}

// The loop guard of code node bodies (code_guard.h, fx/code_node.h): `n` counts one call's
// iterations, fx_loop_total the pixel sample's in every code node; once either passes its cap
// every guarded loop of the sample stops at its next test. The glsl targets the renderer draws
// also raise the node's flag in the buffer it reads back (GeneratedShader::loop_guards).
Piece loop_guard_piece(bool records) {
  const std::string call_cap = std::to_string(kCodeLoopCap), pixel_cap = std::to_string(kCodePixelLoopCap);
  Piece piece;
  piece.fixed.emplace_back("// guards every loop of a code node's body (docs/code-node.md)", LineOrigin{});
  std::vector<std::string> lines;
  if (records)
    lines.push_back("layout(std430, binding = " + std::to_string(kLoopGuardBinding) +
                    ") buffer FxLoopGuards { uint fx_loop_guard_fired[]; };");
  lines.push_back("int fx_loop_total = 0;");
  lines.push_back("bool fx_loop_guard(inout int n, int slot) {");
  lines.push_back("  if (fx_loop_total < 0) return false;");
  lines.push_back("  ++n;");
  lines.push_back("  ++fx_loop_total;");
  lines.push_back("  if (n <= " + call_cap + " && fx_loop_total <= " + pixel_cap + ") return true;");
  if (records) lines.push_back("  atomicOr(fx_loop_guard_fired[slot], n > " + call_cap + " ? 1u : 2u);");
  lines.push_back("  fx_loop_total = -1;");
  lines.push_back("  return false;");
  lines.push_back("}");
  for (std::string& line : lines) piece.fixed.emplace_back(std::move(line), LineOrigin{});
  Declaration decl;
  decl.names = {"fx_loop_guard"};
  piece.decls.push_back(std::move(decl));
  piece.keep.assign(1, 0);
  return piece;
}

}  // namespace

GeneratedShader emit(const GraphIndex& index, const std::vector<int>& order, const std::vector<std::string>& names,
                     const NodeLibrary& library, const CodegenOptions& options) {
  const Graph& graph = *index.graph;
  const TargetInfo& target = target_info(options.target);
  const bool bake = options.bake || target.bakes;
  SourceWriter out;
  GeneratedShader result;
  result.target = options.target;
  result.node_count = static_cast<int>(order.size());

  if (!target.version.empty()) out.line(target.version);
  out.line("// Generated by " + std::string(kGeneratorVersion) + " from \"" + comment_safe(graph.title) + "\" (" +
           std::to_string(order.size()) + " nodes), target " + std::string(target.name) +
           (bake ? ", params baked." : ", params as uniforms."));
  out.line("// Edit the graph, not this file: each node's code is marked // [<id>] <type>.");
  out.line("");
  out.block(target.interface, {});
  out.line("");

  // Params: uniforms (or constants), in schedule order, each with its range or options.
  out.line(bake ? "// ---- params (baked)" : "// ---- params");
  // The baked loop counts (fx_loop_count); only where the target has the fx_frame it reads.
  std::set<std::string> opaque_loops;
  const bool can_hide_loops = options.opaque_loops && target.interface.find("fx_frame") != std::string_view::npos;
  for (int i : order) {
    const Node& node = graph.nodes[i];
    const NodeDef& def = *index.defs[i];
    for (const ParamDef& p : def.params) {
      if (index.feeds[i].count(p.name)) continue;  // driven by a value node
      auto it = node.params.find(p.name);
      std::vector<double> value = value_components(it == node.params.end() ? p.default_value : it->second, p.options);
      std::string uniform = "u_" + names[i] + "_" + p.name;
      // An animated param stays a uniform the host sets per frame; a baking target with its own
      // clock (Shadertoy's iTime) evaluates the track in GLSL instead.
      const AnimationTrack* track = animated_track(graph, node.id, p.name);
      const bool track_in_glsl = track && options.target == Target::Shadertoy;
      const bool camera_kept = target.camera_uniform && node.id == graph.output && is_moving_camera_param(p.name);
      const bool fast = target.enums_baked && options.fast_values &&
                        std::find(p.fast_values.begin(), p.fast_values.end(), value) != p.fast_values.end();
      const bool baked = bake || (target.enums_baked && p.type == ParamType::Enum) || fast;
      const bool live = p.type != ParamType::Enum && options.live_params.count({node.id, p.name}) > 0;
      const bool as_uniform = !baked || (track && !track_in_glsl) || camera_kept || live;
      if (track_in_glsl) {
        out.block(shadertoy_track_glsl(*graph.animation, *track, p, uniform), {node.id, def.source_path, 0});
      } else {
        // GLSL ES forbids initialising a uniform: its host sets every one from the param table.
        const bool initialised = !as_uniform || target.dialect != GlslDialect::Es300;
        out.line((as_uniform ? "uniform " : "const ") + glsl_type(p.type) + " " + uniform +
                     (initialised ? " = " + glsl_literal(p.type, value) : std::string()) + ";" + param_comment(p),
                 {node.id, def.source_path, 0});
      }
      if (as_uniform) result.params.push_back({uniform, node.id, p.name, p.type, value, p.min, p.max, p.has_range});
      else if (fast && !bake)
        result.fast_constants.push_back({uniform, node.id, p.name, p.type, value, p.min, p.max, p.has_range});
      else if (p.loop && can_hide_loops && !track_in_glsl) opaque_loops.insert(uniform);
    }
  }

  // Everything between the params and the entry point, then only what is reached of it.
  std::vector<Piece> pieces;
  for (const auto& fragment : library.prelude_fragments())
    pieces.push_back(cut_piece("// ---- " + fragment.path, fragment.text, {"", fragment.path, 1}));
  // Library code, once per node type, in order of first use.
  std::vector<const NodeDef*> emitted;
  for (int i : order) {
    const NodeDef* def = index.defs[i];
    if (std::find(emitted.begin(), emitted.end(), def) != emitted.end()) continue;
    emitted.push_back(def);
    pieces.push_back(cut_piece("// ---- library: " + def->name, def->library_glsl,
                               {graph.nodes[i].id, def->source_path, def->library_line}));
  }
  // One function per node instance (global code for the output node), dependencies first; in a
  // large graph, single-use sdf nodes inside their consumer's function (inline_nodes.h).
  const size_t first_node = pieces.size();
  std::vector<std::string> bodies(graph.nodes.size());
  std::vector<NodeCode> code(graph.nodes.size());
  for (int i : order) {
    const Node& node = graph.nodes[i];
    const NodeDef& def = *index.defs[i];
    std::string body = opaque_loop_counts(
        substitute(def, hoist::split_instance(def.instance_glsl).body, index.feeds[i], names, i), opaque_loops);
    if (node.code) {
      // A shared graph's loops cannot run unbounded: each condition also tests the guard, whose
      // counter the body's first line declares (on that line, so the body's lines stay its own).
      int loops = 0;
      std::string guarded = code_guard::guard_loops(
          body, "fx_loop_guard(fx_loop_n, " + std::to_string(result.loop_guards.size()) + ")", loops);
      if (loops > 0) {
        body = "int fx_loop_n = 0; " + guarded;
        result.loop_guards.push_back(node.id);
      }
    }
    bodies[i] = std::move(body);
    const LineOrigin origin{node.id, def.source_path, def.instance_line, node.code != nullptr};
    if (def.output == PortType::None) continue;
    code[i].body = origin_lines(bodies[i], origin);
    code[i].frame = origin;
    if (origin.code_body) code[i].frame.line = 0;
    code[i].heading = "// [" + node.id + "] " + def.name;
    if (def.output == PortType::Sdf || def.output == PortType::Fold)
      code[i].bound = substitute(def, def.bound_glsl, index.feeds[i], names, i);
  }
  const bool inline_nodes = static_cast<long long>(order.size()) > options.inline_above_nodes;
  const InlinePlan plan = plan_inlining(index, order, names, std::move(code), inline_nodes);
  for (int i : order) {
    const Node& node = graph.nodes[i];
    const NodeDef& def = *index.defs[i];
    const LineOrigin origin{node.id, def.source_path, def.instance_line, node.code != nullptr};
    const std::string heading = "// [" + node.id + "] " + def.name;
    if (def.output == PortType::None) pieces.push_back(cut_piece(heading, bodies[i], origin));
    else if (!plan.inlined[i])
      pieces.push_back(node_function(heading, "n_" + names[i], instance_signature(def.output, "n_" + names[i]),
                                     plan.body[i], origin));
    // Fold steps have a bound too: the chain's, which `iterate` reads (nodes/core/folds.glsl).
    if ((def.output != PortType::Sdf && def.output != PortType::Fold) || plan.bound_inlined[i]) continue;
    if (plan.bound_statements[i].empty()) {
      pieces.push_back(one_line_function("nb_" + names[i], bound_function(names[i], plan.bound[i]), origin));
    } else {
      std::vector<std::pair<std::string, LineOrigin>> lines;
      for (OriginLine& line : bound_function_lines(names[i], plan.bound_statements[i], plan.bound[i], origin))
        lines.emplace_back(std::move(line.text), line.origin);
      pieces.push_back(function_piece("nb_" + names[i], std::move(lines)));
    }
  }
  // Hoisted values: their globals before the node functions that read them, fx_hoist (which may
  // call value nodes' functions) after every node, called first thing in the entry.
  std::vector<Piece> hoisted_globals;
  std::string hoist_body;
  for (int i : order) {
    const NodeDef& def = *index.defs[i];
    const LineOrigin origin{graph.nodes[i].id, def.source_path, 0};
    for (const hoist::Value& h : hoist::split_instance(def.instance_glsl).values) {
      const std::string global = hoist::global(names[i], h.name);
      hoisted_globals.push_back(one_line_function(global, h.type + " " + global + ";", origin));
      hoist_body += global + " = " + substitute(def, h.glsl, index.feeds[i], names, i) + ";\n";
    }
  }
  std::string entry(target.entry);
  // The display transform (the viewer's resolve) evaluates no node that reads a hoisted value:
  // hoisting there would only compute them for every resolved pixel.
  if (!hoisted_globals.empty() && target.target != Target::Display) {
    pieces.insert(pieces.begin() + static_cast<std::ptrdiff_t>(first_node), hoisted_globals.begin(),
                  hoisted_globals.end());
    pieces.push_back(
        node_function("// values of the params alone, once per pixel (the //--- hoist sections of node files)",
                      "fx_hoist", "void fx_hoist()", hoist_body, {}));
    entry = with_hoist_call(entry);
  }
  if (!result.loop_guards.empty()) {
    const bool records =
        options.target == Target::Glsl || options.target == Target::GlslBaked || options.target == Target::GlslLive;
    pieces.insert(pieces.begin() + static_cast<std::ptrdiff_t>(first_node), loop_guard_piece(records));
  }
  if (!opaque_loops.empty())
    pieces.insert(pieces.begin() + static_cast<std::ptrdiff_t>(first_node),
                  node_function("// a baked loop count the compiler cannot unroll (docs/node-format.md, Loop counts)",
                                std::string(kLoopCount), "int " + std::string(kLoopCount) + "(int n)",
                                "return n + min(fx_frame, 0);", {}));
  std::set<std::string> roots;
  collect_identifiers(entry, roots);
  keep_reachable(pieces, std::move(roots));

  for (size_t k = 0; k < pieces.size(); ++k) {
    if (k == first_node) {
      out.line("");
      out.line("// ---- nodes");
    }
    write_piece(out, pieces[k]);
  }
  out.line("");
  out.block(entry, {});

  result.source = out.take_source();
  result.line_origins = out.take_origins();
  result.hash = structure_hash(result.source);
  return result;
}

}  // namespace fx::passes

namespace fx {

bool same_program(std::string_view a, std::string_view b) {
  size_t i = 0, j = 0;
  while (true) {
    const auto x = passes::next_structure_line(a, i), y = passes::next_structure_line(b, j);
    if (!x || !y) return !x && !y;
    if (*x != *y) return false;
  }
}

}  // namespace fx
