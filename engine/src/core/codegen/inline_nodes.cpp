// SPDX-License-Identifier: MIT
// Single-use sdf nodes written inside their consumer's function (inline_nodes.h: why, and
// which shapes). Works on the substituted bodies, line by line, with comments blanked out so
// that a word in a comment is never taken for code and offsets stay those of the line.
#include "inline_nodes.h"

#include <algorithm>
#include <cctype>

#include "fx/codegen_fragments.h"

namespace fx::passes {

namespace {

using LineOrigin = GeneratedShader::LineOrigin;

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Each line with its comments replaced by spaces (a block comment may span lines).
std::vector<std::string> code_of(const OriginLines& lines) {
  std::vector<std::string> out;
  bool in_block = false;
  for (const OriginLine& line : lines) {
    std::string code = line.text;
    for (size_t k = 0; k < code.size(); ++k) {
      if (in_block) {
        if (code.compare(k, 2, "*/") == 0) {
          code[k] = code[k + 1] = ' ';
          ++k;
          in_block = false;
        } else {
          code[k] = ' ';
        }
      } else if (code.compare(k, 2, "//") == 0) {
        std::fill(code.begin() + static_cast<std::ptrdiff_t>(k), code.end(), ' ');
        break;
      } else if (code.compare(k, 2, "/*") == 0) {
        code[k] = code[k + 1] = ' ';
        ++k;
        in_block = true;
      }
    }
    out.push_back(std::move(code));
  }
  return out;
}

// Where `word` starts in `code` as a whole identifier (not a .member), from `from`; npos if not.
size_t find_word(std::string_view code, std::string_view word, size_t from = 0) {
  for (size_t at = code.find(word, from); at != std::string_view::npos; at = code.find(word, at + 1)) {
    const bool starts = at == 0 || (!word_char(code[at - 1]) && code[at - 1] != '.');
    const bool ends = at + word.size() >= code.size() || !word_char(code[at + word.size()]);
    if (starts && ends) return at;
  }
  return std::string_view::npos;
}

int count_word(std::string_view code, std::string_view word) {
  int n = 0;
  for (size_t at = find_word(code, word); at != std::string_view::npos; at = find_word(code, word, at + 1)) ++n;
  return n;
}

std::string_view trim(std::string_view s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

bool blank(std::string_view s) { return trim(s).empty(); }

// Line k starts a statement at the top level of the body: braces and parentheses closed before
// it, and the code line before it (if any) ends one (so it is not the body of an if, else, for
// or while without braces).
bool starts_top_level_statement(const std::vector<std::string>& code, size_t k) {
  int braces = 0, parens = 0;
  for (size_t j = 0; j < k; ++j)
    for (char c : code[j]) {
      braces += c == '{' ? 1 : c == '}' ? -1 : 0;
      parens += c == '(' ? 1 : c == ')' ? -1 : 0;
    }
  if (braces != 0 || parens != 0) return false;
  for (size_t j = k; j-- > 0;) {
    const std::string_view prev = trim(code[j]);
    if (!prev.empty()) return prev.back() == ';' || prev.back() == '}';
  }
  return true;
}

bool has_directive(const std::vector<std::string>& code) {
  return std::any_of(code.begin(), code.end(), [](const std::string& c) { return c.find('#') != std::string::npos; });
}

// Where the body's one `return` starts in its last line, when that is its last statement;
// npos otherwise (a return in a branch, or code or a comment after it).
size_t final_return(const std::vector<std::string>& code) {
  if (code.empty() || has_directive(code)) return std::string::npos;
  int returns = 0;
  for (const std::string& c : code) returns += count_word(c, "return");
  const std::string_view last = trim(code.back());
  if (returns != 1 || !last.starts_with("return") || !last.ends_with(';') || trim(last.substr(6)) == ";" ||
      !starts_top_level_statement(code, code.size() - 1))
    return std::string::npos;
  return find_word(code.back(), "return");
}

// The offset of the ')' closing the '(' at `open`, npos if the line does not close it.
size_t closing_paren(std::string_view code, size_t open) {
  int depth = 0;
  for (size_t k = open; k < code.size(); ++k) {
    depth += code[k] == '(' ? 1 : code[k] == ')' ? -1 : 0;
    if (depth == 0) return k;
  }
  return std::string_view::npos;
}

bool identifier(std::string_view s) {
  return !s.empty() && !std::isdigit(static_cast<unsigned char>(s[0])) && std::all_of(s.begin(), s.end(), word_char);
}

// Whether `code` (one line) is `return CALL;` or `Sdf NAME = CALL;` with CALL the call of
// `function` at `at`, closed at `close`.
bool whole_statement_call(std::string_view code, size_t at, size_t close) {
  if (trim(code.substr(close + 1)) != ";") return false;
  const std::string_view before = trim(code.substr(0, at));
  if (before == "return") return true;
  if (!before.ends_with('=')) return false;
  const std::string_view declaration = trim(before.substr(0, before.size() - 1));
  const size_t space = declaration.find_first_of(" \t");
  if (space == std::string_view::npos) return false;
  return declaration.substr(0, space) == "Sdf" && identifier(trim(declaration.substr(space)));
}

// Replaces each `nb_<name>()` in `bound` by `local`; how many there were.
int replace_bound_calls(std::string& bound, const std::string& name, const std::string& local) {
  const std::string call = "nb_" + name + "()";
  int n = 0;
  for (size_t at = bound.find(call); at != std::string::npos; at = bound.find(call, at + local.size())) {
    if (at > 0 && word_char(bound[at - 1])) {
      at += 1;
      continue;
    }
    bound.replace(at, call.size(), local);
    ++n;
  }
  return n;
}

}  // namespace

OriginLines origin_lines(std::string_view body, LineOrigin origin) {
  OriginLines out;
  for (std::string_view line : split_lines(body)) {
    out.push_back({std::string(line), origin});
    if (origin.line > 0) ++origin.line;
  }
  while (!out.empty() && blank(out.back().text)) out.pop_back();
  return out;
}

InlinePlan plan_inlining(const GraphIndex& index, const std::vector<int>& order, const std::vector<std::string>& names,
                         std::vector<NodeCode> code, bool enabled) {
  const size_t n = index.graph->nodes.size();
  InlinePlan plan;
  plan.inlined.assign(n, 0);
  plan.bound_inlined.assign(n, 0);
  plan.body.resize(n);
  plan.bound_statements.resize(n);
  plan.bound.resize(n);
  for (int i : order) {
    plan.body[i] = std::move(code[i].body);
    plan.bound[i] = std::move(code[i].bound);
  }
  if (!enabled) return plan;

  // How many inputs each node feeds, over the scheduled nodes (a node feeding two ports, or two
  // nodes, keeps its function: its code would be written twice).
  std::vector<int> uses(n, 0);
  for (int j : order)
    for (const auto& [port, source] : index.feeds[j]) ++uses[source];
  const auto sdf_code = [&](int i) {
    return index.defs[i]->output == PortType::Sdf && index.graph->nodes[i].code == nullptr;
  };

  // Read on each node's own lines, before anything is inlined into them (an inlined block adds
  // no return, balances its braces and mentions no other input of its consumer): where its
  // final `return` is, which stays the last line's.
  std::vector<size_t> return_at(n, std::string::npos);
  std::vector<int> depth(n, 0);
  for (int b : order) {  // dependencies first: an input's own plan is final when its consumer's is made
    if (!sdf_code(b)) continue;
    const std::vector<std::string> caller = code_of(plan.body[b]);
    return_at[b] = final_return(caller);
    if (has_directive(caller)) continue;
    struct Site {
      int node;
      size_t line, at, open, close;
    };
    std::vector<Site> sites;
    for (const auto& [port, a] : index.feeds[b]) {
      if (uses[a] != 1 || !sdf_code(a) || return_at[a] == std::string::npos || depth[a] + 1 > kMaxInlineDepth) continue;
      const std::string function = "n_" + names[a];
      int calls = 0;
      size_t line = 0;
      for (size_t k = 0; k < caller.size(); ++k)
        if (const int c = count_word(caller[k], function)) {
          calls += c;
          line = k;
        }
      if (calls != 1 || !starts_top_level_statement(caller, line)) continue;
      const std::string& call_code = caller[line];
      const size_t at = find_word(call_code, function);
      const size_t open = at + function.size();
      if (open >= call_code.size() || call_code[open] != '(') continue;
      const size_t close = closing_paren(call_code, open);
      if (close == std::string::npos || !whole_statement_call(call_code, at, close)) continue;
      sites.push_back({a, line, at, open, close});
    }
    // From the last line up, so that the lines above a site keep their index.
    std::sort(sites.begin(), sites.end(), [](const Site& x, const Site& y) { return x.line > y.line; });
    for (const Site& site : sites) {
      const int a = site.node;
      // The block: the argument, then the callee's body in a scope of its own whose `p` is it.
      const OriginLine call_line = plan.body[b][site.line];
      const std::string& call_code = caller[site.line];
      const int indent = call_line.indent + static_cast<int>(call_line.text.find_first_not_of(" \t"));
      const std::string point = "np_" + names[a], result = "nr_" + names[a];
      const LineOrigin& frame = code[a].frame;
      OriginLines block;
      block.reserve(plan.body[a].size() + 7);
      const std::string argument(trim(call_code.substr(site.open + 1, site.close - site.open - 1)));
      block.push_back({"vec3 " + point + " = " + argument + ";", call_line.origin, indent});
      block.push_back({code[a].heading, frame, indent});
      block.push_back({"Sdf " + result + ";", frame, indent});
      block.push_back({"{", frame, indent});
      block.push_back({"vec3 p = " + point + ";", frame, indent + 2});
      OriginLines& callee = plan.body[a];
      OriginLine& last = callee.back();
      const size_t value = last.text.find_first_not_of(" \t", return_at[a] + 6);
      last.text = last.text.substr(0, return_at[a]) + result + " = " + last.text.substr(value);
      for (OriginLine& inner : callee) {
        if (!blank(inner.text)) inner.indent += indent + 2;
        block.push_back(std::move(inner));
      }
      callee.clear();
      block.push_back({"}", frame, indent});
      OriginLine rewritten = call_line;
      rewritten.text = call_line.text.substr(0, site.at) + result + call_line.text.substr(site.close + 1);
      block.push_back(std::move(rewritten));

      // The bound follows when only the consumer's bound reads it (not its body).
      const bool body_reads_bound = std::any_of(caller.begin(), caller.end(), [&](const std::string& c) {
        return find_word(c, "nb_" + names[a]) != std::string::npos;
      });
      if (!body_reads_bound && replace_bound_calls(plan.bound[b], names[a], "nbr_" + names[a]) > 0) {
        OriginLines& statements = plan.bound_statements[b];
        statements.insert(statements.end(), std::make_move_iterator(plan.bound_statements[a].begin()),
                          std::make_move_iterator(plan.bound_statements[a].end()));
        plan.bound_statements[a].clear();
        const std::string value = blank(plan.bound[a]) ? std::string("FX_BOUND_ALL") : plan.bound[a];
        statements.push_back({"vec4 nbr_" + names[a] + " = " + value + ";", frame});
        plan.bound_inlined[a] = 1;
      }

      OriginLines& body = plan.body[b];
      body.erase(body.begin() + static_cast<std::ptrdiff_t>(site.line));
      body.insert(body.begin() + static_cast<std::ptrdiff_t>(site.line), std::make_move_iterator(block.begin()),
                  std::make_move_iterator(block.end()));
      plan.inlined[a] = 1;
      depth[b] = std::max(depth[b], depth[a] + 1);
    }
  }
  return plan;
}

OriginLines bound_function_lines(const std::string& name, const OriginLines& statements, const std::string& bound,
                                 const LineOrigin& frame) {
  OriginLines out;
  out.push_back({"vec4 nb_" + name + "() {", frame});
  for (const OriginLine& s : statements) out.push_back({"  " + s.text, s.origin, 0});
  out.push_back({"  return " + (blank(bound) ? std::string("FX_BOUND_ALL") : bound) + ";", frame});
  out.push_back({"}", frame});
  return out;
}

}  // namespace fx::passes
