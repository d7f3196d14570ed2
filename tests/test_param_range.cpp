// SPDX-License-Identifier: MIT
// Inspector slider ranges (editor/model/param_range.h) on the real node library's params.
#include <gtest/gtest.h>

#include "fx/node_library.h"
#include "model/param_range.h"

namespace {

using namespace fx;
using namespace fx::editor;

const ParamDef& param(const std::string& node, const std::string& name) {
  static const NodeLibrary lib = NodeLibrary::builtin();
  const ParamDef* p = lib.find(node)->find_param(name);
  EXPECT_NE(p, nullptr) << node << "." << name;
  return *p;
}

TEST(ParamRange, HugeHardRangeGetsASoftSliderThatHoldsTypedValues) {
  const ParamDef& start = param("fog", "start");  // 0 .. 10000, default 1
  auto r = slider_range(start, 1.0);
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->soft);
  EXPECT_DOUBLE_EQ(r->lo, 0.0);
  EXPECT_DOUBLE_EQ(r->hi, 10.0) << "a pixel of slider is a useful step, not 30 units";
  auto typed = slider_range(start, 300.0);  // Ctrl+click typed 300
  EXPECT_GE(typed->hi, 300.0) << "the slider shows the typed value instead of clamping it";
  EXPECT_DOUBLE_EQ(clamp_to_hard_range(start, 20000.0), 10000.0);
  EXPECT_DOUBLE_EQ(clamp_to_hard_range(start, 300.0), 300.0);
  auto signed_range = slider_range(param("combine_vec3", "x"), 0.0);  // -10000 .. 10000
  EXPECT_DOUBLE_EQ(signed_range->lo, -10.0);
  EXPECT_DOUBLE_EQ(signed_range->hi, 10.0);
}

TEST(ParamRange, MetadataSoftRangeAndLogScale) {
  auto density = slider_range(param("fog", "density"), 0.15);
  ASSERT_TRUE(density);
  EXPECT_TRUE(density->logarithmic);
  EXPECT_DOUBLE_EQ(density->hi, 2.0);
  auto far = slider_range(param("render", "max_distance"), 50.0);
  EXPECT_TRUE(far->logarithmic);
  EXPECT_DOUBLE_EQ(far->lo, 1.0);
  EXPECT_TRUE(slider_range(param("render", "epsilon"), 0.0005)->logarithmic);
}

TEST(ParamRange, ModestRangesAreTheHardRange) {
  auto power = slider_range(param("mandelbulb", "power"), 8.0);  // 1 .. 16
  ASSERT_TRUE(power);
  EXPECT_FALSE(power->soft);
  EXPECT_FALSE(power->logarithmic);
  EXPECT_DOUBLE_EQ(power->lo, 1.0);
  EXPECT_DOUBLE_EQ(power->hi, 16.0);
}

}  // namespace

TEST(ParamRange, EditedFloatsAreSavedAsTheirShortestDecimal) {
  // The inspector's widgets edit 32-bit floats; a file must read 1.3, not 1.2999999523162842.
  EXPECT_EQ(edited_float(1.3f, 0.5), 1.3);
  EXPECT_EQ(edited_float(0.1f, 0.0), 0.1);
  EXPECT_EQ(edited_float(-2.75f, 0.0), -2.75);
  EXPECT_EQ(static_cast<float>(edited_float(1.0f / 3.0f, 0.0)), 1.0f / 3.0f) << "still the same float";
  // A component the widget did not move keeps its exact double, even one no float holds.
  EXPECT_EQ(edited_float(static_cast<float>(0.123456789012), 0.123456789012), 0.123456789012);
}
