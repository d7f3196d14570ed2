// SPDX-License-Identifier: MIT
#pragma once
// What the generator does to a code node's body so that a shared graph cannot hang the GPU
// (docs/code-node.md, "What a shared graph's code can and cannot do"): every loop's condition
// gets an iteration guard, and text the guard could not see through (preprocessor directives,
// line continuations) is refused before that.
#include <string>
#include <string_view>
#include <vector>

namespace fx::code_guard {

// `body` with the condition of every `for`, `while` and `do ... while` loop extended by `guard`
// (a boolean GLSL expression with a side effect: the counter): `for (a; b; c)` becomes
// `for (a; (b) && guard; c)`, `for (;;)` becomes `for (; guard;)`, `while (b)` becomes
// `while ((b) && guard)`, which is also the tail of a do-while. The guard sits in the condition,
// so `continue`, nested loops and loops without braces need nothing else, and it is evaluated
// only when the condition holds (a loop that ends by itself at the cap is not cut). Comments
// are skipped; no newline is added or removed, so each body line stays the user's line.
// `loops` counts the loops guarded.
std::string guard_loops(std::string_view body, std::string_view guard, int& loops);

// Text in a body that would let the GLSL compiler see something else than the guard saw: a
// preprocessor directive ('#' outside a comment: #define could rename `for`, #line would move
// every error) or a backslash (a line continuation can end a comment where the guard sees none).
struct Refused {
  int line = 0;  // 1-based body line
  std::string message;
};
std::vector<Refused> refused_text(std::string_view body);

}  // namespace fx::code_guard
