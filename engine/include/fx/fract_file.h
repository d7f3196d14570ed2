// SPDX-License-Identifier: MIT
#pragma once
// Mandelbulber2's settings files (.fract), read as data: `fxplorer import` maps them to graphs
// (fx/fract_import.h). The format, as the files and `mandelbulber2 --list` show it: `#` comment
// lines (the first ones carry "# version 2.xx"), `[section]` lines ([main_parameters],
// [fractal_1] .. [fractal_9], [keyframes], [frames]...), `key value;` lines
// holding only the values that differ from Mandelbulber2's defaults. Values are numbers with a
// decimal point or a decimal comma (`0,84`), vectors of numbers, booleans (`true`/`false`),
// colours as three 16-bit hex channels (`ff00 95a2 0`), enums as numbers, and text (paths).
// Nothing here knows what a key means; the reader only keeps what the file says, where it says it.
#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fx {

// A .fract file larger than this is refused (the largest of Mandelbulber2's examples is ~40 KiB).
inline constexpr size_t kMaxFractFileBytes = 4u * 1024 * 1024;

struct FractValue {
  std::string text;  // as written, without the ';'
  int line = 0;      // 1-based line in the file
};

// One `[name]` section's `key value;` lines (a key given twice: the last wins, as Mandelbulber2 reads it).
struct FractSection {
  std::map<std::string, FractValue> values;
  int line = 0;  // of the `[name]` line
  const FractValue* find(std::string_view key) const;
};

struct FractFile {
  std::string path;     // for diagnostics
  std::string version;  // "2.02" from "# version 2.02"; "" when the file gives none
  std::map<std::string, FractSection> sections;
  // [keyframes] and [frames]: their rows as text (`frame;main_camera_x;...`, then `0;1,5;...`),
  // not parsed as keys; fx/fract_import.h reads them as tracks.
  std::map<std::string, std::vector<FractValue>> tables;
  std::string description;  // [description]: free text (often HTML), its lines joined

  const FractSection* section(std::string_view name) const;
  // A value of [main_parameters] (or another section), none when the file does not set it.
  const FractValue* find(std::string_view section, std::string_view key) const;
};

// Reads the text of a .fract file. Throws InputError ("FILE:LINE: ...") for a file that is not
// one: no section before the first key, a line that is neither comment, section nor `key value;`,
// a key that is not [A-Za-z0-9_]+, more than kMaxFractFileBytes.
FractFile parse_fract(std::string_view text, const std::string& path);
FractFile load_fract_file(const std::string& path);

// The value kinds. Each throws InputError naming the file, the line and the key when the text is
// not of that kind (or is not finite).
double fract_number(const FractFile& file, const FractValue& value, std::string_view key);
std::vector<double> fract_numbers(const FractFile& file, const FractValue& value, std::string_view key, size_t count);
bool fract_bool(const FractFile& file, const FractValue& value, std::string_view key);
// Three 16-bit hex channels ("ffff 8000 0") as linear 0..1 values (channel / 65535).
std::array<double, 3> fract_colour(const FractFile& file, const FractValue& value, std::string_view key);

}  // namespace fx
