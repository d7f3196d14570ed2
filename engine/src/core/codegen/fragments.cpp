// SPDX-License-Identifier: MIT
// Top-level GLSL declarations and the identifiers they use (fx/codegen_fragments.h). A small scanner, not a
// parser: it tracks comments, braces and parentheses, which is all the shape the node library's
// top level has (functions, prototypes, structs, constants, globals, preprocessor lines).
#include "fx/codegen_fragments.h"

#include <cctype>

namespace fx::passes {

namespace {

bool ident_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// `line` without its comments; `in_block` carries a /* comment across lines.
std::string strip_comments(std::string_view line, bool& in_block) {
  std::string code;
  for (size_t i = 0; i < line.size(); ++i) {
    if (in_block) {
      if (line.substr(i, 2) == "*/") {
        in_block = false;
        ++i;
      }
      continue;
    }
    if (line.substr(i, 2) == "//") break;
    if (line.substr(i, 2) == "/*") {
      in_block = true;
      ++i;
      continue;
    }
    code += line[i];
  }
  return code;
}

struct Token {
  std::string text;
  bool ident = false;
  bool member = false;  // right after a '.'
};

std::vector<Token> tokenize(std::string_view code) {
  std::vector<Token> out;
  for (size_t i = 0; i < code.size();) {
    char c = code[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (ident_start(c)) {
      size_t j = i;
      while (j < code.size() && ident_char(code[j])) ++j;
      bool member = !out.empty() && out.back().text == ".";
      out.push_back({std::string(code.substr(i, j - i)), true, member});
      i = j;
    } else if (std::isdigit(static_cast<unsigned char>(c))) {
      size_t j = i;  // a number, suffixes and exponent letters included (1e10, 2u)
      while (j < code.size() && (ident_char(code[j]) || code[j] == '.')) ++j;
      out.push_back({std::string(code.substr(i, j - i))});
      i = j;
    } else {
      out.push_back({std::string(1, c)});
      ++i;
    }
  }
  return out;
}

// The names a complete top-level declaration introduces; empty when it cannot tell.
std::vector<std::string> declared_names(const std::vector<Token>& t) {
  if (t.empty()) return {};
  if (t[0].text == "struct")
    return t.size() > 1 && t[1].ident ? std::vector<std::string>{t[1].text} : std::vector<std::string>{};
  int depth = 0;
  bool in_init = false;
  std::vector<std::string> names;
  for (size_t i = 0; i < t.size(); ++i) {
    const std::string& s = t[i].text;
    if (s == "layout" && i + 1 < t.size() && t[i + 1].text == "(") {  // layout(...) qualifiers name nothing
      while (i < t.size() && t[i].text != ")") ++i;
      continue;
    }
    if (depth == 0 && !in_init && s == "(") {
      // A function (definition or prototype), unless a variable was already named.
      if (names.empty() && i > 0 && t[i - 1].ident) return {t[i - 1].text};
      return names;
    }
    if (s == "(" || s == "[" || s == "{") ++depth;
    else if (s == ")" || s == "]" || s == "}") --depth;
    if (depth != 0) continue;
    const bool ends_declarator = s == "=" || s == "," || s == ";" || s == "[";
    if (ends_declarator && !in_init && i > 0 && t[i - 1].ident) names.push_back(t[i - 1].text);
    if (s == "=") in_init = true;
    if (s == "," || s == ";") in_init = false;
  }
  return names;
}

bool blank(std::string_view line) { return line.find_first_not_of(" \t\r") == std::string_view::npos; }

}  // namespace

void collect_identifiers(std::string_view glsl, std::set<std::string>& out) {
  bool in_block = false;
  for (std::string_view line : split_lines(glsl))
    for (const Token& t : tokenize(strip_comments(line, in_block)))
      if (t.ident && !t.member) out.insert(t.text);
}

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

std::vector<Declaration> split_declarations(std::string_view glsl) {
  const std::vector<std::string_view> lines = split_lines(glsl);
  std::vector<Declaration> out;
  bool in_block = false;
  int comment_start = -1;  // first of the comment lines right above, -1 if none
  int open = -1;           // first line of the declaration being read, -1 between declarations
  int depth = 0;
  std::string code;
  auto finish = [&](int last, bool always) {
    Declaration d;
    d.first_line = open;
    d.line_count = last - open + 1;
    d.blank_before = open == 0 || blank(lines[open - 1]);
    std::vector<Token> tokens = tokenize(code);
    d.names = always ? std::vector<std::string>{} : declared_names(tokens);
    d.always = always || d.names.empty();
    for (const Token& t : tokens)
      if (t.ident && !t.member) d.uses.insert(t.text);
    out.push_back(std::move(d));
    open = -1;
    comment_start = -1;
    depth = 0;
    code.clear();
  };
  for (int i = 0; i < static_cast<int>(lines.size()); ++i) {
    const bool was_in_block = in_block;
    const std::string line_code = strip_comments(lines[i], in_block);
    if (open < 0) {
      if (blank(lines[i]) && !was_in_block) {
        comment_start = -1;
        continue;
      }
      if (blank(line_code)) {  // a comment line: attaches to the declaration below it
        if (comment_start < 0) comment_start = i;
        continue;
      }
      open = comment_start >= 0 ? comment_start : i;
      if (line_code.find_first_not_of(" \t") != std::string::npos &&
          line_code[line_code.find_first_not_of(" \t")] == '#') {
        code = line_code;
        finish(i, true);
        continue;
      }
    }
    code += line_code;
    code += '\n';
    for (char c : line_code) {
      if (c == '{' || c == '(') ++depth;
      else if (c == '}' || c == ')') --depth;
    }
    const size_t last = line_code.find_last_not_of(" \t\r");
    if (depth <= 0 && last != std::string::npos && (line_code[last] == '}' || line_code[last] == ';')) finish(i, false);
  }
  if (open >= 0) finish(static_cast<int>(lines.size()) - 1, true);  // unfinished: keep it whole
  return out;
}

}  // namespace fx::passes
