// SPDX-License-Identifier: MIT
#include "fx/fract_file.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "fx/diagnostics.h"

namespace fx {

namespace {

[[noreturn]] void refuse(const std::string& path, int line, const std::string& message) {
  Diagnostic d;
  d.file = path;
  d.line = line;
  d.message = message;
  throw InputError({d});
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool is_key(std::string_view s) {
  if (s.empty() || s.size() > 128) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

// A number written with a decimal point or a decimal comma; none unless the whole token is one.
std::optional<double> number_token(std::string_view token) {
  if (token.empty() || token.size() > 64) return std::nullopt;
  std::string t(token);
  for (char& c : t)
    if (c == ',') c = '.';
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::vector<std::string_view> tokens(std::string_view s) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    size_t j = i;
    while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

std::string kind_error(std::string_view key, const FractValue& v, std::string_view expected) {
  std::string shown = v.text.substr(0, 60);
  for (char& c : shown)
    if (static_cast<unsigned char>(c) < 0x20) c = '?';
  return "key '" + std::string(key) + "': '" + shown + "' is not " + std::string(expected);
}

}  // namespace

const FractValue* FractSection::find(std::string_view key) const {
  auto it = values.find(std::string(key));
  return it == values.end() ? nullptr : &it->second;
}

const FractSection* FractFile::section(std::string_view name) const {
  auto it = sections.find(std::string(name));
  return it == sections.end() ? nullptr : &it->second;
}

const FractValue* FractFile::find(std::string_view name, std::string_view key) const {
  const FractSection* s = section(name);
  return s ? s->find(key) : nullptr;
}

FractFile parse_fract(std::string_view text, const std::string& path) {
  if (text.size() > kMaxFractFileBytes)
    refuse(path, 0,
           "larger than a Mandelbulber2 settings file may be (" + std::to_string(kMaxFractFileBytes) + " bytes)");
  FractFile file;
  file.path = path;
  FractSection* current = nullptr;
  std::string table;  // inside [keyframes] or [frames]: its name
  bool description = false;
  int line_no = 0;
  size_t at = 0;
  while (at <= text.size()) {
    size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = trim(text.substr(at, end - at));
    at = end + 1;
    ++line_no;
    if (line.empty()) {
      if (end == text.size()) break;
      continue;
    }
    if (line.front() == '#') {
      if (constexpr std::string_view tag = "# version"; line.substr(0, tag.size()) == tag && file.version.empty())
        file.version = std::string(trim(line.substr(tag.size())));
      continue;
    }
    if (line.front() == '[') {
      if (line.back() != ']' || !is_key(line.substr(1, line.size() - 2)))
        refuse(path, line_no, "'" + std::string(line.substr(0, 60)) + "' is not a [section] line");
      const std::string name(line.substr(1, line.size() - 2));
      table = name == "keyframes" || name == "frames" ? name : "";
      description = name == "description";
      current = description ? nullptr : &file.sections[name];
      if (description) continue;
      if (current->line == 0) current->line = line_no;
      continue;
    }
    if (!table.empty()) {
      file.tables[table].push_back({std::string(line), line_no});
      continue;
    }
    if (description) {
      if (file.description.size() < 64 * 1024)
        file.description += (file.description.empty() ? "" : "\n") + std::string(line);
      continue;
    }
    if (current == nullptr) refuse(path, line_no, "a value before the first [section] line: not a .fract file");
    if (line.back() != ';') refuse(path, line_no, "a settings line ends with ';' ('key value;')");
    line.remove_suffix(1);
    const size_t space = line.find_first_of(" \t");
    const std::string_view key = line.substr(0, space);
    if (!is_key(key)) refuse(path, line_no, "'" + std::string(key.substr(0, 60)) + "' is not a settings key");
    const std::string_view value = space == std::string_view::npos ? std::string_view{} : trim(line.substr(space));
    current->values[std::string(key)] = {std::string(value), line_no};
    if (end == text.size()) break;
  }
  if (file.sections.empty()) refuse(path, 0, "no [section] in the file: not a Mandelbulber2 settings file");
  return file;
}

FractFile load_fract_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) refuse(path, 0, "cannot read the file");
  std::string text;
  text.resize(kMaxFractFileBytes + 1);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(in.gcount()));
  return parse_fract(text, path);
}

double fract_number(const FractFile& file, const FractValue& value, std::string_view key) {
  const auto t = tokens(value.text);
  std::optional<double> v = t.size() == 1 ? number_token(t[0]) : std::nullopt;
  if (!v) refuse(file.path, value.line, kind_error(key, value, "a finite number"));
  return *v;
}

std::vector<double> fract_numbers(const FractFile& file, const FractValue& value, std::string_view key, size_t count) {
  const auto t = tokens(value.text);
  std::vector<double> out;
  for (std::string_view token : t)
    if (auto v = number_token(token)) out.push_back(*v);
  if (t.size() != count || out.size() != count)
    refuse(file.path, value.line, kind_error(key, value, std::to_string(count) + " finite numbers"));
  return out;
}

bool fract_bool(const FractFile& file, const FractValue& value, std::string_view key) {
  if (value.text == "true" || value.text == "1") return true;
  if (value.text == "false" || value.text == "0") return false;
  refuse(file.path, value.line, kind_error(key, value, "true or false"));
}

std::array<double, 3> fract_colour(const FractFile& file, const FractValue& value, std::string_view key) {
  const auto t = tokens(value.text);
  std::array<double, 3> out{};
  bool ok = t.size() == 3;
  for (size_t i = 0; ok && i < 3; ++i) {
    ok = !t[i].empty() && t[i].size() <= 4;
    unsigned channel = 0;
    for (char c : t[i]) {
      const int d = std::isdigit(static_cast<unsigned char>(c)) ? c - '0'
                    : (c >= 'a' && c <= 'f')                    ? c - 'a' + 10
                    : (c >= 'A' && c <= 'F')                    ? c - 'A' + 10
                                                                : -1;
      if (d < 0) ok = false;
      channel = channel * 16 + static_cast<unsigned>(std::max(d, 0));
    }
    out[i] = channel / 65535.0;
  }
  if (!ok) refuse(file.path, value.line, kind_error(key, value, "a colour of three 16-bit hex channels"));
  return out;
}

}  // namespace fx
