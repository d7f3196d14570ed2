// SPDX-License-Identifier: MIT
// The WebGL rules glslang does not apply (webgl_rules.h), read from glslang's parse tree. Each one
// was seen to fail a real page in Chromium before it was added here.
#include "webgl_rules.h"

#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ShaderLang.h>

#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string_view>

namespace fx::webgl_rules {

namespace {

bool reserved_by_webgl(std::string_view name) { return name.starts_with("webgl_") || name.starts_with("_webgl_"); }

// "f(vf3;f1;" -> "f": glslang's function names carry their parameter types.
std::string plain_name(const glslang::TString& mangled) {
  const std::string s(mangled.c_str());
  return s.substr(0, s.find('('));
}

class Scan : public glslang::TIntermTraverser {
 public:
  Scan(int line_offset, std::vector<ShaderMessage>& out) : line_offset_(line_offset), out_(out) {}

  bool visitSelection(glslang::TVisit, glslang::TIntermSelection* node) override {
    // An if statement is a selection of type void; a ?: has the type of its operands.
    const glslang::TType& type = node->getType();
    if (type.getBasicType() == glslang::EbtStruct)
      report(node->getLoc(), "'?:' on a structure (" + std::string(type.getTypeName().c_str()) +
                                 "): WebGL refuses it (ANGLE: \"ternary operator is not allowed for structures\"); "
                                 "write if/else");
    else if (type.isArray()) report(node->getLoc(), "'?:' on an array: WebGL refuses it (ANGLE); write if/else");
    return true;
  }

  void visitSymbol(glslang::TIntermSymbol* node) override {
    check_name(node->getLoc(), node->getName().c_str());
    check_type(node->getLoc(), node->getType());
  }

  bool visitAggregate(glslang::TVisit visit, glslang::TIntermAggregate* node) override {
    if (visit != glslang::EvPreVisit) return true;
    if (node->getOp() == glslang::EOpFunction) {
      current_ = node->getName().c_str();
      functions_[current_].loc = node->getLoc();
      check_name(node->getLoc(), plain_name(node->getName()));
      const glslang::TIntermSequence& parts = node->getSequence();
      if (!parts.empty())
        if (const glslang::TIntermAggregate* params = parts[0]->getAsAggregate();
            params && params->getOp() == glslang::EOpParameters &&
            static_cast<int>(params->getSequence().size()) > kMaxFunctionParameters)
          report(node->getLoc(), "'" + plain_name(node->getName()) + "' has " +
                                     std::to_string(params->getSequence().size()) + " parameters: WebGL allows " +
                                     std::to_string(kMaxFunctionParameters));
    } else if (node->getOp() == glslang::EOpFunctionCall && !current_.empty()) {
      functions_[current_].callees.insert(node->getName().c_str());
    }
    return true;
  }

  // The longest chain of calls from main, main counted as one (ANGLE's count).
  void check_call_depth() {
    std::map<std::string, int> depth;  // the longest chain starting at a function, itself counted
    // Iterative post-order over the call graph (glslang's link refused recursion; a cycle here
    // would only stop the walk).
    std::vector<std::pair<std::string, bool>> stack{{"main(", false}};
    std::set<std::string> open;
    while (!stack.empty()) {
      auto [name, expanded] = stack.back();
      stack.pop_back();
      if (depth.count(name)) continue;
      const auto it = functions_.find(name);
      if (!expanded) {
        if (!open.insert(name).second) continue;
        stack.push_back({name, true});
        if (it != functions_.end())
          for (const std::string& callee : it->second.callees)
            if (!depth.count(callee)) stack.push_back({callee, false});
        continue;
      }
      int deepest = 0;
      if (it != functions_.end())
        for (const std::string& callee : it->second.callees)
          if (const auto d = depth.find(callee); d != depth.end()) deepest = std::max(deepest, d->second);
      depth[name] = deepest + 1;
    }
    const auto main_depth = depth.find("main(");
    if (main_depth == depth.end() || main_depth->second <= kMaxCallDepth) return;
    // Name the function past the limit on the deepest chain: its line names the node that made it.
    std::string at = "main(";
    std::string chain = "main";
    for (int level = 1; level <= kMaxCallDepth; ++level) {
      const auto it = functions_.find(at);
      if (it == functions_.end()) break;
      std::string next;
      for (const std::string& callee : it->second.callees)
        if (const auto d = depth.find(callee); d != depth.end() && d->second == depth[at] - 1) next = callee;
      if (next.empty()) break;
      at = next;
      if (level <= 2) chain += " -> " + plain_name(glslang::TString(at.c_str()));
    }
    const auto where = functions_.find(at);
    report(where != functions_.end() ? where->second.loc : glslang::TSourceLoc{},
           "calls nest " + std::to_string(main_depth->second) + " functions deep (" + chain +
               " -> ...; a chain of nodes is a chain of calls): WebGL allows " + std::to_string(kMaxCallDepth));
  }

 private:
  struct Function {
    glslang::TSourceLoc loc;
    std::set<std::string> callees;
  };

  void check_name(const glslang::TSourceLoc& loc, const std::string& name) {
    if (reserved_by_webgl(name) && reported_names_.insert(name).second)
      report(loc, "'" + name + "': WebGL reserves names starting with webgl_ or _webgl_");
  }

  void check_type(const glslang::TSourceLoc& loc, const glslang::TType& type) {
    if (type.getBasicType() != glslang::EbtStruct || !type.getStruct()) return;
    if (!checked_structs_.insert(type.getStruct()).second) return;
    check_name(loc, type.getTypeName().c_str());
    for (const glslang::TTypeLoc& member : *type.getStruct()) {
      check_name(member.loc, member.type->getFieldName().c_str());
      check_type(member.loc, *member.type);
    }
  }

  void report(const glslang::TSourceLoc& loc, const std::string& message) {
    out_.push_back({loc.line - line_offset_, "", message});
  }

  int line_offset_;
  std::vector<ShaderMessage>& out_;
  std::string current_;
  std::map<std::string, Function> functions_;
  std::set<std::string> reported_names_;
  std::set<const glslang::TTypeList*> checked_structs_;
};

// glslang: "WARNING: 0:12: 'a__b' : identifiers containing consecutive underscores ("__") are
// reserved"; ANGLE makes that an error. (A macro name with "__" is only a warning in both.)
void double_underscores(const std::string& log, int line_offset, std::vector<ShaderMessage>& out) {
  static const std::regex kWarning(
      R"(^WARNING: (?:\d+|\w+):(\d+): '([^']*)' : identifiers containing consecutive underscores.*$)");
  std::istringstream lines(log);
  std::string line;
  std::set<std::string> seen;
  while (std::getline(lines, line)) {
    std::smatch m;
    if (std::regex_match(line, m, kWarning) && seen.insert(m[2]).second)
      out.push_back({std::stoi(m[1]) - line_offset, "",
                     "'" + m[2].str() + "': WebGL reserves names containing \"__\" (glslang only warns)"});
  }
}

}  // namespace

std::vector<ShaderMessage> check(glslang::TShader& shader, const std::string& log, int line_offset) {
  std::vector<ShaderMessage> out;
  double_underscores(log, line_offset, out);
  glslang::TIntermediate* intermediate = shader.getIntermediate();
  if (!intermediate || !intermediate->getTreeRoot()) return out;
  Scan scan(line_offset, out);
  intermediate->getTreeRoot()->traverse(&scan);
  scan.check_call_depth();
  if (scan.getMaxDepth() > kMaxTreeDepth)
    out.push_back({0, "",
                   "the shader's expressions and blocks nest " + std::to_string(scan.getMaxDepth()) +
                       " deep: WebGL refuses more than " + std::to_string(kMaxTreeDepth) +
                       " (ANGLE: \"Expression too complex\")"});
  return out;
}

}  // namespace fx::webgl_rules
