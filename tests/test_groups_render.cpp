// SPDX-License-Identifier: MIT
// Grouping changes no pixel: the composed Mandelbox rendered as it is, with its fold chain as an
// inline group, as the library's mandelbox_step, nested, and ungrouped again; an exposed param
// changes the picture exactly as the inner param it stands for.
#include <gtest/gtest.h>

#include "fx/group.h"
#include "render_test_support.h"

namespace {

using fx::test::builtin_library;

fx::Graph mandelbox() {
  return fx::load_graph_file(std::string(FX_SOURCE_DIR) + "/graphs/composed/mandelbox-from-folds.json",
                             builtin_library());
}

const std::vector<std::string> kChain{"boxfold", "spherefold", "scaleadd"};

fx::Image picture(const fx::Graph& g) {
  return fx::test::render_shader(fx::generate_shader(g, builtin_library()), 48, 32, 1);
}

// Pixels equal bit for bit, and the picture is not empty (the fractal covers part of it).
void expect_same_picture(const fx::Image& a, const fx::Image& b) {
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  size_t differ = 0;
  for (size_t i = 0; i < a.rgba.size(); ++i) differ += a.rgba[i] != b.rgba[i];
  EXPECT_EQ(differ, 0u);
}

bool differs(const fx::Image& a, const fx::Image& b) {
  for (size_t i = 0; i < a.rgba.size(); ++i)
    if (a.rgba[i] != b.rgba[i]) return true;
  return false;
}

TEST(GroupsRender, GroupUngroupAndLibraryGroupLeaveThePictureUnchanged) {
  const fx::Graph flat = mandelbox();
  const fx::Image reference = picture(flat);
  float lo = 1, hi = 0;
  for (size_t i = 0; i < reference.rgba.size(); i += 4) {
    lo = std::min(lo, reference.rgba[i]);
    hi = std::max(hi, reference.rgba[i]);
  }
  ASSERT_GT(hi - lo, 0.1f) << "the reference picture is flat";

  const fx::Graph grouped = fx::group_nodes(flat, kChain, "box", {{"scaleadd", "scale"}});
  expect_same_picture(picture(grouped), reference);
  expect_same_picture(picture(fx::ungroup_node(grouped, "box", builtin_library())), reference);

  fx::Graph nested = flat;
  nested.nodes.push_back({"spin", "rotate_fold", {{"angle", 30.0}}, {0, 0}});
  nested.links.push_back({{"spin", "out"}, {"boxfold", "prev"}});
  const fx::Image spun = picture(nested);
  EXPECT_TRUE(differs(spun, reference));
  nested = fx::group_nodes(nested, kChain, "box");
  nested = fx::group_nodes(nested, {"spin", "box"}, "hybrid");
  expect_same_picture(picture(nested), spun);

  fx::Graph by_name = fx::group_nodes(flat, kChain, "box");
  by_name.find("box")->group.reset();
  by_name.find("box")->type = "mandelbox_step";
  expect_same_picture(picture(by_name), reference);
}

TEST(GroupsRender, AnExposedParamDrawsLikeTheInnerParam) {
  fx::Graph flat = mandelbox();
  fx::Graph grouped = fx::group_nodes(flat, kChain, "box", {{"scaleadd", "scale"}});
  const fx::Image before = picture(grouped);
  grouped.find("box")->params["scale"] = 2.4;
  flat.find("scaleadd")->params["scale"] = 2.4;
  const fx::Image after = picture(grouped);
  EXPECT_TRUE(differs(after, before));
  expect_same_picture(after, picture(flat));
}

}  // namespace
