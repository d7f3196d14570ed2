// SPDX-License-Identifier: MIT
// Mandelbulber2's settings files read as data (fx/fract_file.h): the value kinds as the files
// write them, the sections, and a clear one-line refusal of what is not one.
#include <gtest/gtest.h>

#include "fx/diagnostics.h"
#include "fx/fract_file.h"

namespace {

using fx::FractFile;
using fx::parse_fract;

const char* const kScene = R"(# Mandelbulber settings file
# version 2.09
# only modified parameters
[description]
<h3>A scene</h3>
<b>with</b> notes
[main_parameters]
camera 1,5 -2,25 0;
formula_1 8;
background_color_1 ffff 8000 0;
hdr true;
N 20;
N 30;
file_background /usr/share/mandelbulber2/textures/background.jpg;
[fractal_1]
mandelbox_scale -1,5;
[fractal_2]
IFS_scale 3;
[keyframes]
frame;camera_x;camera_y
0;1,5;2
)";

std::string refusal(const std::string& text) {
  try {
    parse_fract(text, "s.fract");
  } catch (const fx::InputError& e) {
    EXPECT_EQ(e.diagnostics().size(), 1u);
    return e.diagnostics().front().to_string();
  }
  return "";
}

TEST(FractFile, ValuesAreKeptWhereTheFileSaysThem) {
  const FractFile f = parse_fract(kScene, "s.fract");
  EXPECT_EQ(f.version, "2.09");
  ASSERT_NE(f.find("main_parameters", "camera"), nullptr);
  EXPECT_EQ(f.find("main_parameters", "camera")->line, 8);
  EXPECT_EQ(f.find("fractal_2", "IFS_scale")->text, "3") << "another formula slot's settings are kept as written";
  EXPECT_EQ(f.find("main_parameters", "N")->text, "30") << "a key given twice: the last wins";
  EXPECT_EQ(f.find("main_parameters", "file_background")->text, "/usr/share/mandelbulber2/textures/background.jpg");
  EXPECT_EQ(f.find("fractal_1", "N"), nullptr);
  EXPECT_EQ(f.description, "<h3>A scene</h3>\n<b>with</b> notes") << "free text, not keys";
  EXPECT_EQ(f.section("description"), nullptr);
  ASSERT_EQ(f.tables.count("keyframes"), 1u);
  EXPECT_EQ(f.tables.at("keyframes").size(), 2u) << "[keyframes] rows are kept as text";
  EXPECT_EQ(f.tables.at("keyframes")[1].text, "0;1,5;2");
  EXPECT_EQ(f.tables.at("keyframes")[1].line, 21);
}

TEST(FractFile, DecimalCommasHexColoursAndBooleans) {
  const FractFile f = parse_fract(kScene, "s.fract");
  EXPECT_EQ(fx::fract_numbers(f, *f.find("main_parameters", "camera"), "camera", 3),
            (std::vector<double>{1.5, -2.25, 0}));
  EXPECT_DOUBLE_EQ(fx::fract_number(f, *f.find("fractal_1", "mandelbox_scale"), "mandelbox_scale"), -1.5);
  const auto c = fx::fract_colour(f, *f.find("main_parameters", "background_color_1"), "background_color_1");
  EXPECT_DOUBLE_EQ(c[0], 1.0);
  EXPECT_DOUBLE_EQ(c[1], 0x8000 / 65535.0);
  EXPECT_DOUBLE_EQ(c[2], 0.0);
  EXPECT_TRUE(fx::fract_bool(f, *f.find("main_parameters", "hdr"), "hdr"));
}

TEST(FractFile, AValueOfTheWrongKindNamesTheFileLineAndKey) {
  const FractFile f = parse_fract(kScene, "s.fract");
  try {
    fx::fract_number(f, *f.find("main_parameters", "camera"), "camera");
    FAIL() << "three numbers are not one";
  } catch (const fx::InputError& e) {
    EXPECT_EQ(e.diagnostics().front().to_string(), "s.fract:8: key 'camera': '1,5 -2,25 0' is not a finite number");
  }
  EXPECT_THROW(fx::fract_colour(f, *f.find("main_parameters", "formula_1"), "formula_1"), fx::InputError);
  EXPECT_THROW(fx::fract_bool(f, *f.find("main_parameters", "formula_1"), "formula_1"), fx::InputError);
  const FractFile inf = parse_fract("[main_parameters]\nfov 1e999;\nfov2 nan;\n", "i.fract");
  EXPECT_THROW(fx::fract_number(inf, *inf.find("main_parameters", "fov"), "fov"), fx::InputError);
  EXPECT_THROW(fx::fract_number(inf, *inf.find("main_parameters", "fov2"), "fov2"), fx::InputError);
}

TEST(FractFile, WhatIsNotASettingsFileIsOneLine) {
  EXPECT_EQ(refusal("fov 1;\n"), "s.fract:1: a value before the first [section] line: not a .fract file");
  EXPECT_EQ(refusal("[main_parameters]\nfov 1\n"), "s.fract:2: a settings line ends with ';' ('key value;')");
  EXPECT_EQ(refusal("[main_parameters]\nf-ov 1;\n"), "s.fract:2: 'f-ov' is not a settings key");
  EXPECT_EQ(refusal("[main parameters]\n"), "s.fract:1: '[main parameters]' is not a [section] line");
  EXPECT_EQ(refusal("{\"format\": \"fxplorer-graph\"}\n"),
            "s.fract:1: a value before the first [section] line: not a .fract file");
  EXPECT_EQ(refusal("# nothing\n"), "s.fract: no [section] in the file: not a Mandelbulber2 settings file");
  EXPECT_NE(refusal(std::string(fx::kMaxFractFileBytes + 1, '#')).find("larger than"), std::string::npos);
}

}  // namespace
