// SPDX-License-Identifier: MIT
#pragma once
// The code node's test scenes, shared by tests/core/test_code_node.cpp and
// tests/test_code_node_render.cpp: one sdf node 'ball' (a code sphere or the built-in one) lit and
// rendered from -z.
#include <gtest/gtest.h>

#include <string>

namespace fx::test {

inline std::string replace(std::string text, const std::string& from, const std::string& to) {
  size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// A lit scene around one sdf node 'ball' (its JSON given), seen from -z.
inline std::string scene(const std::string& ball) {
  return R"({"format": "fxplorer-graph", "version": 4, "output": "render", "nodes": [)" + ball +
         R"(, {"id": "sun", "type": "phong", "params": {}},
  {"id": "render", "type": "render", "params": {"camera_position": [0, 0.5, -3.5], "max_steps": 96}}],
 "links": [{"from": "ball.out", "to": "render.scene"}, {"from": "sun.out", "to": "render.light"}]})";
}

// A code sphere: the built-in sphere's body, param and bound, written in the graph.
inline const std::string kCodeSphere = R"graph({"id": "ball", "type": "code", "params": {"radius": 1.1},
  "code": {"output": "sdf", "doc": "A sphere.",
  "params": [{"name": "radius", "type": "float", "default": 1, "min": 0.001, "max": 100, "doc": "Radius."}],
  "bound": "vec4(0.0, 0.0, 0.0, $radius)",
  "body": "return Sdf(length(p) - $radius, fx_trap_update(fx_trap_init(), p));\n"}})graph";
inline const std::string kBuiltinSphere = R"({"id": "ball", "type": "sphere", "params": {"radius": 1.1}})";

}  // namespace fx::test
