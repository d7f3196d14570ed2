// SPDX-License-Identifier: MIT
// Loop guards and refused text of code node bodies (code_guard.h), and the message a fired
// guard gives (fx/codegen.h, LoopGuardHit).
#include "code_guard.h"

#include <cctype>

#include "fx/code_node.h"
#include "fx/codegen.h"

namespace fx::code_guard {

namespace {

bool identifier_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Where the comment that starts at `at` ends (past "*/", or at the newline of a // comment);
// `at` itself when none starts there. An unclosed /* runs to the end, as it does for glslang.
size_t comment_end(std::string_view text, size_t at) {
  if (at + 1 >= text.size() || text[at] != '/') return at;
  if (text[at + 1] == '/') {
    const size_t end = text.find('\n', at);
    return end == std::string_view::npos ? text.size() : end;
  }
  if (text[at + 1] == '*') {
    const size_t end = text.find("*/", at + 2);
    return end == std::string_view::npos ? text.size() : end + 2;
  }
  return at;
}

// Past white space and comments from `at`.
size_t skip_blank(std::string_view text, size_t at) {
  while (at < text.size()) {
    if (std::isspace(static_cast<unsigned char>(text[at]))) {
      ++at;
      continue;
    }
    const size_t end = comment_end(text, at);
    if (end == at) break;
    at = end;
  }
  return at;
}

// The ')' that closes the '(' at `open`, and the ';' at its top level; npos when unclosed.
size_t closing_paren(std::string_view text, size_t open, std::vector<size_t>& semicolons) {
  int depth = 0;
  for (size_t k = open; k < text.size();) {
    const size_t end = comment_end(text, k);
    if (end != k) {
      k = end;
      continue;
    }
    const char c = text[k];
    if (c == '(') ++depth;
    else if (c == ')' && --depth == 0) return k;
    else if (c == ';' && depth == 1) semicolons.push_back(k);
    ++k;
  }
  return std::string_view::npos;
}

// `cond` (the text of a loop condition, maybe blank or only comments) with the guard after it.
std::string guarded_condition(std::string_view cond, std::string_view guard) {
  if (cond.empty()) return " " + std::string(guard);  // for (;;): for (; guard;)
  if (skip_blank(cond, 0) == cond.size()) return std::string(cond) + std::string(guard);
  // Leading white space stays outside: "for (int i = 0; (i < 10) && guard; ++i)".
  size_t lead = 0;
  while (lead < cond.size() && (cond[lead] == ' ' || cond[lead] == '\t')) ++lead;
  return std::string(cond.substr(0, lead)) + "(" + std::string(cond.substr(lead)) + ") && " + std::string(guard);
}

}  // namespace

std::string guard_loops(std::string_view body, std::string_view guard, int& loops) {
  loops = 0;
  std::string out;
  out.reserve(body.size() + 64);
  size_t k = 0;
  while (k < body.size()) {
    const size_t end = comment_end(body, k);
    if (end != k) {
      out.append(body, k, end - k);
      k = end;
      continue;
    }
    const char c = body[k];
    if (std::isdigit(static_cast<unsigned char>(c))) {  // a number: "1for" is no keyword
      const size_t start = k;
      while (k < body.size() && (identifier_char(body[k]) || body[k] == '.')) ++k;
      out.append(body, start, k - start);
      continue;
    }
    if (!identifier_start(c)) {
      out += c;
      ++k;
      continue;
    }
    size_t word_end = k;
    while (word_end < body.size() && identifier_char(body[word_end])) ++word_end;
    const std::string_view word = body.substr(k, word_end - k);
    const bool loop_keyword = word == "for" || word == "while";
    const size_t open = loop_keyword ? skip_blank(body, word_end) : word_end;
    std::vector<size_t> semicolons;
    const size_t close =
        loop_keyword && open < body.size() && body[open] == '(' ? closing_paren(body, open, semicolons) : body.npos;
    // A `for` header has two top-level ';'; anything else is left for glslang to report.
    const bool for_header = word == "for" && semicolons.size() == 2;
    if (close == body.npos || (word == "for" && !for_header) || (word == "while" && !semicolons.empty())) {
      out.append(word);
      k = word_end;
      continue;
    }
    ++loops;
    out.append(body, k, open + 1 - k);  // the keyword, what follows it, and '('
    if (for_header) {
      out.append(body, open + 1, semicolons[0] - open);  // the init and its ';'
      out += guarded_condition(body.substr(semicolons[0] + 1, semicolons[1] - semicolons[0] - 1), guard);
      out.append(body, semicolons[1], close + 1 - semicolons[1]);
    } else {
      out += guarded_condition(body.substr(open + 1, close - open - 1), guard);
      out += ')';
    }
    k = close + 1;  // the loop's body is scanned on: its own loops are guarded too
  }
  return out;
}

std::vector<Refused> refused_text(std::string_view body) {
  std::vector<Refused> refused;
  int line = 1;
  for (size_t k = 0; k < body.size();) {
    const size_t end = comment_end(body, k);
    if (end != k) {
      for (size_t j = k; j < end; ++j) {
        if (body[j] == '\\') refused.push_back({line, "a backslash (a line continuation) is not allowed in a body"});
        line += body[j] == '\n';
      }
      k = end;
      continue;
    }
    const char c = body[k];
    if (c == '#') {
      size_t word = k + 1;
      while (word < body.size() && (body[word] == ' ' || body[word] == '\t')) ++word;
      size_t word_end = word;
      while (word_end < body.size() && identifier_char(body[word_end])) ++word_end;
      const std::string name(body.substr(word, word_end - word));
      refused.push_back({line, "preprocessor directives (" + (name.empty() ? std::string("#") : "#" + name) +
                                   ") are not allowed in a body: use a const or a function instead"});
    } else if (c == '\\') {
      refused.push_back({line, "a backslash (a line continuation) is not allowed in a body"});
    }
    line += c == '\n';
    ++k;
  }
  return refused;
}

}  // namespace fx::code_guard

namespace fx {

std::string loop_guard_message(const LoopGuardHit& hit) {
  return std::string(hit.pixel_cap ? "the code nodes' loops ran past " + std::to_string(kCodePixelLoopCap) +
                                         " iterations in one pixel"
                                   : "a loop ran past " + std::to_string(kCodeLoopCap) + " iterations") +
         "; the picture is cut short";
}

}  // namespace fx
