// SPDX-License-Identifier: MIT
// graphs/fxplorer-graph.schema.json: every example graph validates against it, and bad
// documents do not. The checker below implements the subset of JSON Schema 2020-12 the schema
// uses, and refuses any other keyword, so the schema cannot say more than is checked.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "test_support.h"
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kSchemaPath = fs::path(FX_SOURCE_DIR) / "graphs" / "fxplorer-graph.schema.json";

json read_json(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

// type, required, properties, additionalProperties, items, pattern, const, enum, minItems,
// maxItems, $ref (a JSON pointer into this schema, for the recursive group) with $defs;
// annotations ($schema, $id, title, description, $comment) are ignored.
class SchemaChecker {
 public:
  explicit SchemaChecker(json schema) : schema_(std::move(schema)) { check_keywords(schema_, ""); }

  // Problems with doc, one per line ("/nodes/0/id: ..."); empty when it validates.
  std::vector<std::string> validate(const json& doc) const {
    std::vector<std::string> errors;
    validate(schema_, doc, "", errors);
    return errors;
  }

  // Keywords the schema uses that this checker does not implement (should be none).
  const std::vector<std::string>& unsupported() const { return unsupported_; }

 private:
  json schema_;
  std::vector<std::string> unsupported_;

  void check_keywords(const json& s, const std::string& where) {
    static const std::set<std::string> kKnown{"$schema",     "$id",        "title",
                                              "description", "$comment",   "type",
                                              "required",    "properties", "additionalProperties",
                                              "items",       "pattern",    "const",
                                              "enum",        "minItems",   "maxItems",
                                              "$ref",        "$defs"};
    if (s.is_boolean()) return;
    if (!s.is_object()) {
      unsupported_.push_back(where + ": a schema must be an object or a bool");
      return;
    }
    for (const auto& [key, value] : s.items()) {
      if (!kKnown.count(key)) unsupported_.push_back(where + "/" + key);
      if (key == "properties")
        for (const auto& [name, sub] : value.items()) check_keywords(sub, where + "/properties/" + name);
      if (key == "additionalProperties" || key == "items") check_keywords(value, where + "/" + key);
      if (key == "$defs")
        for (const auto& [name, sub] : value.items()) check_keywords(sub, where + "/$defs/" + name);
    }
  }

  static bool has_type(const json& v, const std::string& type) {
    if (type == "object") return v.is_object();
    if (type == "array") return v.is_array();
    if (type == "string") return v.is_string();
    if (type == "boolean") return v.is_boolean();
    if (type == "null") return v.is_null();
    if (type == "number") return v.is_number();
    if (type == "integer")
      return v.is_number_integer() || (v.is_number_float() && std::floor(v.get<double>()) == v.get<double>());
    return false;
  }

  void validate(const json& s, const json& v, const std::string& at, std::vector<std::string>& errors) const {
    const std::string where = at.empty() ? "(root)" : at;
    if (s.is_object() && s.contains("$ref"))
      validate(schema_.at(json::json_pointer(s["$ref"].get<std::string>().substr(1))), v, at, errors);
    if (s.is_boolean()) {
      if (!s.get<bool>()) errors.push_back(where + ": not allowed");
      return;
    }
    if (s.contains("type")) {
      std::vector<std::string> types =
          s["type"].is_array() ? s["type"].get<std::vector<std::string>>() : std::vector<std::string>{s["type"]};
      if (std::none_of(types.begin(), types.end(), [&](const std::string& t) { return has_type(v, t); })) {
        errors.push_back(where + ": expected type " + s["type"].dump() + ", got " + v.type_name());
        return;
      }
    }
    if (s.contains("const") && v != s["const"]) errors.push_back(where + ": expected " + s["const"].dump());
    if (s.contains("enum") && std::find(s["enum"].begin(), s["enum"].end(), v) == s["enum"].end())
      errors.push_back(where + ": not one of " + s["enum"].dump());
    if (s.contains("pattern") && v.is_string() &&
        !std::regex_search(v.get<std::string>(), std::regex(s["pattern"].get<std::string>(), std::regex::ECMAScript)))
      errors.push_back(where + ": " + v.dump() + " does not match " + s["pattern"].get<std::string>());
    if (v.is_object()) {
      if (s.contains("required"))
        for (const auto& name : s["required"])
          if (!v.contains(name.get<std::string>())) errors.push_back(where + ": missing " + name.dump());
      for (const auto& [key, value] : v.items()) {
        const std::string child = at + "/" + key;
        if (s.contains("properties") && s["properties"].contains(key))
          validate(s["properties"][key], value, child, errors);
        else if (s.contains("additionalProperties")) validate(s["additionalProperties"], value, child, errors);
      }
    }
    if (v.is_array()) {
      if (s.contains("minItems") && v.size() < s["minItems"].get<size_t>())
        errors.push_back(where + ": fewer than " + s["minItems"].dump() + " items");
      if (s.contains("maxItems") && v.size() > s["maxItems"].get<size_t>())
        errors.push_back(where + ": more than " + s["maxItems"].dump() + " items");
      if (s.contains("items"))
        for (size_t i = 0; i < v.size(); ++i) validate(s["items"], v[i], at + "/" + std::to_string(i), errors);
    }
  }
};

const SchemaChecker& checker() {
  static const SchemaChecker c(read_json(kSchemaPath));
  return c;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

TEST(GraphSchema, IsDraft2020WithOnlyCheckedKeywords) {
  json schema = read_json(kSchemaPath);
  EXPECT_EQ(schema["$schema"], "https://json-schema.org/draft/2020-12/schema");
  EXPECT_TRUE(checker().unsupported().empty()) << joined(checker().unsupported());
}

TEST(GraphSchema, EveryExampleGraphValidates) {
  auto graphs = fx::test::example_graph_files();
  ASSERT_GE(graphs.size(), 1u);
  for (const fs::path& p : graphs) {
    auto errors = checker().validate(read_json(p));
    EXPECT_TRUE(errors.empty()) << p.string() << ":\n" << joined(errors);
  }
}

json good_graph() {
  return json::parse(R"({
    "format": "fxplorer-graph", "version": 1, "title": "t", "description": "", "author": "", "output": "render",
    "nodes": [
      {"id": "ball", "type": "sphere", "position": [0, 0], "params": {"radius": 1.5}},
      {"id": "render", "type": "render", "position": [200, 0],
       "params": {"camera_position": [0, 0, -3], "threshold": "footprint", "max_steps": 64}}
    ],
    "links": [{"from": "ball.out", "to": "render.scene"}]
  })");
}

TEST(GraphSchema, MinimalGraphValidates) {
  EXPECT_TRUE(checker().validate(good_graph()).empty()) << joined(checker().validate(good_graph()));
}

// Groups (format version 3): a graph with an inline group, and every shipped group file (a group
// file is the group object with its own format and version).
TEST(GraphSchema, GroupedGraphsAndGroupFilesValidate) {
  const json grouped = read_json(fs::path(FX_TEST_DATA_DIR) / "groups" / "mandelbox-grouped.json");
  EXPECT_TRUE(checker().validate(grouped).empty()) << joined(checker().validate(grouped));
  int files = 0;
  for (const auto& e : fs::directory_iterator(fs::path(FX_SOURCE_DIR) / "nodes" / "groups")) {
    json doc = good_graph();
    doc["version"] = 3;
    doc["nodes"].push_back({{"id", "g"}, {"type", "group"}, {"group", read_json(e.path())}});
    EXPECT_TRUE(checker().validate(doc).empty()) << e.path() << "\n" << joined(checker().validate(doc));
    ++files;
  }
  EXPECT_GE(files, 4);
  json bad = grouped;
  bad["nodes"][0]["group"]["nodes"][0]["colour"] = 1;
  EXPECT_EQ(joined(checker().validate(bad)), "/nodes/0/group/nodes/0/colour: not allowed\n");
}

// Each bad document, and the line the checker gives for it.
TEST(GraphSchema, BadDocumentsFail) {
  struct Case {
    const char* what;
    json::json_pointer pointer;
    json value;
    std::string expected;
  };
  const std::vector<Case> cases{
      {"wrong format", json::json_pointer("/format"), "shadertoy", "/format: expected \"fxplorer-graph\""},
      {"newer version", json::json_pointer("/version"), 5, "/version: not one of [1,2,3,4]"},
      {"animation key without a value", json::json_pointer("/animation"),
       json::parse(R"({"tracks": [{"param": "ball.radius", "keys": [{"time": 0}]}]})"),
       "/animation/tracks/0/keys/0: missing \"value\""},
      {"unknown interpolation", json::json_pointer("/animation"),
       json::parse(
           R"({"tracks": [{"param": "ball.radius", "keys": [{"time": 0, "value": 1, "interpolation": "cubic"}]}]})"),
       "/animation/tracks/0/keys/0/interpolation: not one of [\"step\",\"linear\",\"smooth\",\"ease\"]"},
      {"version as text", json::json_pointer("/version"), "1", "/version: expected type \"integer\", got string"},
      {"unknown top-level key", json::json_pointer("/titel"), "x", "/titel: not allowed"},
      {"unsafe id", json::json_pointer("/nodes/0/id"), "3d-ball",
       "/nodes/0/id: \"3d-ball\" does not match ^[A-Za-z_][A-Za-z0-9_]{0,63}$"},
      {"id too long", json::json_pointer("/nodes/0/id"), std::string(65, 'a'),
       "/nodes/0/id: \"" + std::string(65, 'a') + "\" does not match ^[A-Za-z_][A-Za-z0-9_]{0,63}$"},
      {"position of 3", json::json_pointer("/nodes/0/position"), json::array({0, 0, 0}),
       "/nodes/0/position: more than 2 items"},
      {"param as object", json::json_pointer("/nodes/0/params/radius"), json::object({{"value", 1}}),
       "/nodes/0/params/radius: expected type [\"number\",\"boolean\",\"string\",\"array\"], got object"},
      {"vector of strings", json::json_pointer("/nodes/1/params/camera_position"), json::array({"a", 1}),
       "/nodes/1/params/camera_position/0: expected type \"number\", got string"},
      {"link without a port", json::json_pointer("/links/0/from"), "ball",
       "/links/0/from: \"ball\" does not match ^[A-Za-z_][A-Za-z0-9_]{0,63}\\.[A-Za-z_][A-Za-z0-9_]*$"},
      {"unknown node key", json::json_pointer("/nodes/0/pos"), json::array({0, 0}), "/nodes/0/pos: not allowed"},
  };
  for (const Case& c : cases) {
    json doc = good_graph();
    doc[c.pointer] = c.value;
    EXPECT_EQ(checker().validate(doc), std::vector<std::string>{c.expected}) << c.what;
  }
  json doc = good_graph();
  doc.erase("nodes");
  EXPECT_EQ(checker().validate(doc), std::vector<std::string>{"(root): missing \"nodes\""});
  doc = good_graph();
  doc["nodes"][0].erase("type");
  doc["links"][0].erase("to");
  EXPECT_EQ(checker().validate(doc),
            (std::vector<std::string>{"/links/0: missing \"to\"", "/nodes/0: missing \"type\""}));
  EXPECT_EQ(checker().validate(json::array()), std::vector<std::string>{"(root): expected type \"object\", got array"});
}

TEST(GraphSchema, BadFilesThatAreBadJsonShapeFailTheSchema) {
  // The loader's bad inputs that the schema can see (others need the node library).
  for (const char* name : {"wrong_format.json", "newer_version.json", "bad_id.json", "no_output.json"}) {
    json doc = read_json(fs::path(FX_TEST_DATA_DIR) / "bad" / name);
    if (std::string(name) == "no_output.json") {
      EXPECT_TRUE(checker().validate(doc).empty()) << name << ": the schema cannot know which types are outputs";
    } else {
      EXPECT_FALSE(checker().validate(doc).empty()) << name;
    }
  }
}

}  // namespace
