// SPDX-License-Identifier: MIT
#include "fract_formulas.h"

namespace fx {

namespace {

using Vec = std::vector<double>;

// The Mandelbox (Lowe): box fold, sphere fold, z = scale z (+ c, added by the importer). Its radii
// are plain there and squared here.
ImportedFormula mandelbox(FormulaScene& f) {
  FractReader& r = f.r;
  const double scale = r.number(f.section, "mandelbox_scale", 2.0);
  const double min_r = r.number(f.section, "mandelbox_folding_min_radius", 0.5);
  const double fixed_r = r.number(f.section, "mandelbox_folding_fixed_radius", 1.0);
  const double limit = r.number(f.section, "mandelbox_folding_limit", 1.0);
  r.expect(f.section, "mandelbox_folding_value", 2.0, "the box fold here reflects at the limit (value 2)");
  ImportedFormula out;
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

// Formula ids and names as Mandelbulber2 2.20 lists them; those without a builder are named in
// the refusal.
constexpr FractFormula kFormulas[] = {
    {1, "none", nullptr},
    {2, "Mandelbulb", nullptr},
    {3, "Mandelbulb power 2", nullptr},
    {4, "Hypercomplex", nullptr},
    {5, "Quaternion", nullptr},
    {7, "Menger sponge", menger},
    {8, "Mandelbox", mandelbox},
    {10, "Kaleidoscopic IFS", nullptr},
    {16, "Box Fold Bulb Pow 2", nullptr},
    {103, "Pseudo Kleinian", nullptr},
    {110, "Sierpinski 3D", nullptr},
    {113, "Menger Smooth", nullptr},
};

}  // namespace

const FractFormula* find_fract_formula(int id) {
  for (const auto& f : kFormulas)
    if (f.id == id) return &f;
  return nullptr;
}

}  // namespace fx
