// SPDX-License-Identifier: MIT
#pragma once
// What an inspector slider spans: a param's hard range (metadata min/max) is what the shader
// accepts; the slider covers a soft range of useful values (metadata soft_min/soft_max, or, for a
// huge hard range such as fog start 0-10000, a span from the default's size) so a click does not
// jump by thousands. A typed value (Ctrl+click) may go past the soft range up to the hard one.
#include <optional>

#include "fx/node_library.h"

namespace fx::editor {

struct SliderRange {
  double lo = 0, hi = 1;
  bool logarithmic = false;
  bool soft = false;  // narrower than the hard range
};

// The slider for a float or int param holding `current`; nullopt when the param has no range (a
// drag field then). The range always holds `current`.
std::optional<SliderRange> slider_range(const ParamDef& def, double current);

// A typed or dragged value brought inside the hard range.
double clamp_to_hard_range(const ParamDef& def, double value);

// The value an inspector widget edited as a 32-bit float, as the double a graph file should hold:
// the shortest decimal that reads back as the same float (1.3f is 1.3, not 1.2999999523162842),
// so a saved file carries no float noise. `before` is kept when the widget did not change it (a
// vec3 whose x was dragged keeps its y and z exactly as they were).
double edited_float(float edited, double before);

}  // namespace fx::editor
