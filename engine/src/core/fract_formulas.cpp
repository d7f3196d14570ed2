// SPDX-License-Identifier: MIT
#include "fract_formulas.h"

#include <algorithm>

namespace fx {

namespace {

using Vec = std::vector<double>;
using KeyMap = std::vector<std::pair<std::string, std::string>>;  // Mandelbulber2 key, param

// A node of `type` with the params `keys` names set from the scene, each read as the param's type
// and kept in its range (a clamp is reported). The nodes written for Mandelbulber2's formulas take
// its defaults as theirs, so a key the file does not set needs no value here. Numbers and vectors
// are their keys unchanged, so a [keyframes] column of one animates the param.
ImportedNode from_keys(FormulaScene& f, const std::string& type, const KeyMap& keys) {
  FractReader& r = f.r;
  ImportedNode node{type, {}};
  const NodeDef* def = r.library().find(type);
  for (const auto& [key, param] : keys) {
    const ParamDef* p = def ? def->find_param(param) : nullptr;
    if (!p || !r.has(f.section, key)) {
      r.take(f.section, key);
      continue;
    }
    if (p->type == ParamType::Bool) {
      node.params[param] = r.flag(f.section, key, false);
      continue;
    }
    if (p->type == ParamType::Vec3) {
      const auto v = r.vec3(f.section, key, {0, 0, 0});
      Vec clamped;
      for (double c : v) clamped.push_back(p->has_range ? std::clamp(c, p->min, p->max) : c);
      if (clamped != Vec(v.begin(), v.end()))
        r.note(key + ": " + type + "." + param + " goes from " + fract_show(p->min) + " to " + fract_show(p->max) +
               " in each component, so clamped");
      node.params[param] = clamped;
    } else {
      node.params[param] = r.within(type, param, r.number(f.section, key, 0), key);
    }
    node.keys[param] = key;
  }
  return node;
}

// The Mandelbox (Lowe): box fold, sphere fold, z = scale z (+ c, added by the importer). Its radii
// are plain there and squared here.
ImportedFormula mandelbox(FormulaScene& f) {
  FractReader& r = f.r;
  const double scale = r.number(f.section, "mandelbox_scale", 2.0);
  const double min_r = r.number(f.section, "mandelbox_folding_min_radius", 0.5);
  const double fixed_r = r.number(f.section, "mandelbox_folding_fixed_radius", 1.0);
  const double limit = r.number(f.section, "mandelbox_folding_limit", 1.0);
  ImportedFormula out;
  // Its fold value is absolute: a component beyond +-limit becomes +-value - it, which is the plain
  // box fold (a reflection at the limit) only when value = 2 limit. That, a moved sphere fold or
  // turned folds take the whole Mandelbulber2 step.
  const double value = r.number(f.section, "mandelbox_folding_value", 2.0);
  const bool turned = r.flag(f.section, "mandelbox_main_rotation_enabled", false) ||
                      r.flag(f.section, "mandelbox_rotations_enabled", false);
  if (value != 2.0 * limit || r.vec3(f.section, "mandelbox_offset", {0, 0, 0}) != std::array<double, 3>{0, 0, 0} ||
      turned) {
    KeyMap keys = {{"mandelbox_scale", "scale"},
                   {"mandelbox_folding_limit", "limit"},
                   {"mandelbox_folding_value", "fold_value"},
                   {"mandelbox_folding_min_radius", "min_radius"},
                   {"mandelbox_folding_fixed_radius", "fixed_radius"},
                   {"mandelbox_offset", "sphere_offset"},
                   {"mandelbox_main_rotation_enabled", "main_rotation"},
                   {"mandelbox_rotation_main", "main_angles"},
                   {"mandelbox_rotations_enabled", "plane_rotations"}};
    const char* axes[] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
      keys.push_back({"mandelbox_rotation_pos_" + std::to_string(a + 1), std::string("pos_") + axes[a]});
      keys.push_back({"mandelbox_rotation_neg_" + std::to_string(a + 1), std::string("neg_") + axes[a]});
    }
    out.steps = {from_keys(f, "mandelbox_fold", keys)};
    if (turned)
      r.note("mandelbox rotations: drawn with the Kaleidoscopic IFS's angle convention, not checked for the Mandelbox");
    return out;
  }
  const double min_r2 = r.within("sphere_fold", "min_radius2", min_r * min_r, "mandelbox_folding_min_radius");
  const double fixed_r2 = r.within("sphere_fold", "fixed_radius2", fixed_r * fixed_r, "mandelbox_folding_fixed_radius");
  const double fold_limit = r.within("box_fold", "limit", limit, "mandelbox_folding_limit");
  out.steps = {{"box_fold", {{"limit", fold_limit}}, {{"limit", "mandelbox_folding_limit"}}},
               {"sphere_fold", {{"min_radius2", min_r2}, {"fixed_radius2", fixed_r2}}},
               {"scale_offset",
                {{"scale", scale}, {"mode", std::string("constant")}, {"offset", Vec{0, 0, 0}}},
                {{"scale", "mandelbox_scale"}}}};
  out.whole = ImportedNode{"mandelbox",
                           {{"scale", r.within("mandelbox", "scale", scale, "mandelbox_scale")},
                            {"min_radius2", min_r2},
                            {"fixed_radius2", fixed_r2},
                            {"fold_limit", fold_limit},
                            {"iterations", r.within("mandelbox", "iterations", f.iterations, "N")},
                            {"bailout", r.within("mandelbox", "bailout", f.bailout, "bailout")}},
                           {{"scale", "mandelbox_scale"}, {"fold_limit", "mandelbox_folding_limit"}}};
  return out;
}

// The Menger sponge as a folding IFS: the classic one (scale 3, corner cubes at 1, 1, 1), as
// Mandelbulber2's formula has no parameters; the box estimate.
ImportedFormula menger(FormulaScene& f) {
  ImportedFormula out;
  out.adds_c = false;
  out.estimate = "box";
  out.steps = {{"abs_fold", {}},
               {"menger_fold", {}},
               {"scale_offset", {{"scale", 3.0}, {"mode", std::string("ifs")}, {"offset", Vec{1, 1, 1}}}},
               {"plane_fold", {{"normal", Vec{0, 0, 1}}, {"offset", -1.0}}}};
  out.whole = ImportedNode{"menger", {{"iterations", f.r.within("menger", "iterations", f.iterations, "N")}}};
  return out;
}

// The Kaleidoscopic IFS (Knighty): abs, up to nine plane folds each turned first, a rotation
// about the centre, an edge fold, z = scale z - offset (scale - 1); the linear estimate.
ImportedFormula kaleidoscopic_ifs(FormulaScene& f) {
  ImportedFormula out;
  out.adds_c = false;
  KeyMap keys = {{"IFS_scale", "scale"},       {"IFS_offset", "offset"},
                 {"IFS_abs_x", "abs_x"},       {"IFS_abs_y", "abs_y"},
                 {"IFS_abs_z", "abs_z"},       {"IFS_menger_sponge_mode", "menger_mode"},
                 {"IFS_rotation", "rotation"}, {"IFS_edge_enabled", "edge_enabled"},
                 {"IFS_edge", "edge"}};
  for (int i = 0; i < 9; ++i) {
    const std::string n = std::to_string(i);
    for (const char* field : {"enabled_", "direction_", "distance_", "intensity_"})
      keys.push_back({std::string("IFS_") + field + n, field + n});
    keys.push_back({"IFS_rotations_" + n, "rotation_" + n});
  }
  ImportedNode step = from_keys(f, "ifs_fold", keys);
  // Mandelbulber2 2.20 applies both rotations whatever this says (its renders with and without).
  f.r.take(f.section, "IFS_rotation_enabled");
  out.steps = {std::move(step)};
  return out;
}

// Sierpinski 3D (DarkBeam's): the tetrahedral folds, z = scale z - offset (scale - 1) on the
// iterations of its window, an optional rotation.
ImportedFormula sierpinski_3d(FormulaScene& f) {
  ImportedFormula out;
  out.adds_c = false;
  out.steps = {from_keys(f, "sierpinski3d_step",
                         {{"transf_scaleA_2", "scale"},
                          {"transf_offset_111", "offset"},
                          {"transf_function_enabled", "normal"},
                          {"transf_function_enabled_false", "reverse"},
                          {"transf_start_iterations_C", "offset_start"},
                          {"transf_stop_iterations_C", "offset_stop"},
                          {"transf_function_enabledR_false", "rotation_enabled"},
                          {"transf_rotation", "rotation"},
                          {"transf_start_iterations_R", "rotation_start"},
                          {"transf_stop_iterations_R", "rotation_stop"}})};
  return out;
}

// Menger Smooth (Knighty's): the sponge with smooth abs, sort and middle-plane fold.
ImportedFormula menger_smooth(FormulaScene& f) {
  ImportedFormula out;
  out.adds_c = false;
  out.steps = {from_keys(f, "menger_smooth",
                         {{"transf_scale_3", "scale"},
                          {"transf_offset_0005", "smoothing"},
                          {"transf_offset_1105", "offset"},
                          {"transf_rotation_enabled", "rotation_enabled"},
                          {"transf_rotation", "rotation"},
                          {"transf_start_iterations_R", "rotation_start"},
                          {"transf_stop_iterations_R", "rotation_stop"}})};
  return out;
}

// Benesi's fast power-2 pine tree: its own + c, per axis; the log estimate.
ImportedFormula benesi_pine_tree(FormulaScene& f) {
  ImportedFormula out;
  out.adds_c = false;  // the step adds c itself, times its multiplier
  out.estimate = "log";
  out.steps = {from_keys(f, "benesi_pine_tree",
                         {{"transf_constant_multiplier_100", "c_multiplier"}, {"transf_angle_0", "angle"}})};
  return out;
}

// Mandelbulber2's Mandelbulb: the triplex power in the latitude form (asin, z up) with angle
// offsets in degrees, added before the power multiplies them; the log estimate.
ImportedFormula mandelbulb(FormulaScene& f) {
  ImportedFormula out;
  out.estimate = "log";
  out.steps = {
      from_keys(f, "bulb_asin",
                {{"power", "power"}, {"alpha_angle_offset", "alpha_offset"}, {"beta_angle_offset", "beta_offset"}})};
  return out;
}

// The squarings, each with Mandelbulber2's derivative dr = 2 r dr (no + 1 for the constant).
ImportedFormula squaring(const std::string& step) {
  ImportedFormula out;
  out.estimate = "log";
  out.c_in_derivative = false;
  out.steps = {{step, {}}};
  return out;
}
ImportedFormula mandelbulb_power_2(FormulaScene&) { return squaring("bulb_pow2"); }      // White, Nylander
ImportedFormula hypercomplex(FormulaScene&) { return squaring("hypercomplex_square"); }  // Makin's, 4D
ImportedFormula quaternion(FormulaScene&) { return squaring("quaternion_square"); }

// The pseudo-Kleinian (Knighty, Theli-at): its own end estimate, so a node of its own and no
// chain step (it cannot take part in a hybrid yet).
ImportedFormula pseudo_kleinian(FormulaScene& f) {
  ImportedFormula out;
  out.adds_c = false;
  ImportedNode whole = from_keys(f, "pseudo_kleinian",
                                 {{"transf_addition_constant_0777", "csize"},
                                  {"transf_minimum_radius_05", "size_r2"},
                                  {"transf_addition_constant", "offset"},
                                  {"analyticDE_tweak_005", "de_tweak"},
                                  {"analyticDE_scale_1", "thickness"},
                                  {"analyticDE_offset_0", "de_offset"}});
  whole.params["iterations"] = f.r.within("pseudo_kleinian", "iterations", f.iterations, "N");
  whole.params["bailout"] = f.r.within("pseudo_kleinian", "bailout", f.bailout, "bailout");
  out.whole = std::move(whole);
  return out;
}

// Formula ids and names as Mandelbulber2 2.20 lists them; those without a builder are named in
// the refusal.
constexpr FractFormula kFormulas[] = {
    {1, "none", nullptr},
    {2, "Mandelbulb", mandelbulb},
    {3, "Mandelbulb power 2", mandelbulb_power_2},
    {4, "Hypercomplex", hypercomplex},
    {5, "Quaternion", quaternion},
    {7, "Menger sponge", menger},
    {8, "Mandelbox", mandelbox},
    {10, "Kaleidoscopic IFS", kaleidoscopic_ifs},
    {16, "Box Fold Bulb Pow 2", nullptr},
    {17, "Smooth Mandelbox", nullptr},
    {19, "Aexion's Quadray Sets", nullptr},
    {51, "Msltoe Sym2 Mod", nullptr},
    {72, "Riemann Sphere Msltoe", nullptr},
    {18, "Mandelbox Vary Scale 4D", nullptr},
    {66, "Benesi Pine Tree", benesi_pine_tree},
    {73, "Amazing Surf", nullptr},
    {77, "Amazing Surf Mod1", nullptr},
    {91, "Mandelbox Menger", nullptr},
    {97, "Amazing Surf Multi", nullptr},
    {101, "Pseudo Kleinian std DE", nullptr},
    {103, "Pseudo Kleinian", pseudo_kleinian},
    {110, "Sierpinski 3D", sierpinski_3d},
    {113, "Menger Smooth", menger_smooth},
};

}  // namespace

const FractFormula* find_fract_formula(int id) {
  for (const auto& f : kFormulas)
    if (f.id == id) return &f;
  return nullptr;
}

}  // namespace fx
