/* fxnode
{
  "name": "sierpinski3d_step",
  "category": "fold",
  "output": "fold",
  "doc": "Mandelbulber's Sierpinski 3D (formula 110, DarkBeam's): tetrahedral folds, optional rotation, z = scale z - offset (scale - 1); no + c.",
  "inputs": [
    {"name": "prev", "type": "fold", "optional": true, "doc": "The step that runs before this one (chain steps here)."}
  ],
  "params": [
    {"name": "scale", "type": "float", "default": 2.0, "min": -10.0, "max": 10.0, "doc": "Sierpinski scale (MB2 transf_scaleA_2)."},
    {"name": "offset", "type": "vec3", "default": [1.0, 1.0, 1.0], "min": -10.0, "max": 10.0, "doc": "IFS centre, the tetrahedron's corner (MB2 transf_offset_111)."},
    {"name": "normal", "type": "bool", "default": true, "doc": "The folds across x + y = 0, x + z = 0, y + z = 0 (MB2 transf_function_enabled, 'normal')."},
    {"name": "reverse", "type": "bool", "default": false, "doc": "The folds across x - y = 0, x - z = 0, y - z = 0 (MB2 transf_function_enabled_false, 'reverse')."},
    {"name": "offset_start", "type": "int", "default": 0, "min": 0, "max": 250, "doc": "First iteration that subtracts the offset (MB2 transf_start_iterations_C)."},
    {"name": "offset_stop", "type": "int", "default": 250, "min": 0, "max": 250, "doc": "Iteration from which the offset is no longer subtracted (MB2 transf_stop_iterations_C)."},
    {"name": "rotation_enabled", "type": "bool", "default": false, "doc": "Rotate z at the end of each iteration, after the scale and offset (MB2 transf_function_enabledR_false; placement unconfirmed)."},
    {"name": "rotation", "type": "vec3", "default": [0.0, 0.0, 0.0], "min": -360.0, "max": 360.0, "doc": "Rotation, degrees: gamma about x, then beta about y, then alpha about z (MB2 transf_rotation)."},
    {"name": "rotation_start", "type": "int", "default": 0, "min": 0, "max": 250, "doc": "First iteration that rotates (MB2 transf_start_iterations_R)."},
    {"name": "rotation_stop", "type": "int", "default": 250, "min": 0, "max": 250, "doc": "Iteration from which no rotation is done (MB2 transf_stop_iterations_R)."}
  ]
}
*/
// One iteration. The rotation's place (after the scale and offset) is the best of those tried
// against Mandelbulber's render of "sierpinski 3D 001" (IoU 0.75, not a match: see REPORT.md).
void fx_sierpinski3d_step(inout FoldState s, bool nrm, bool rev, bool do_off, bool do_rot, mat3 m,
                          float scale, vec4 terms) {
  vec3 z = s.z;
  if (nrm) {
    if (z.x + z.y < 0.0) z.xy = -z.yx;
    if (z.x + z.z < 0.0) z.xz = -z.zx;
    if (z.y + z.z < 0.0) z.yz = -z.zy;
  }
  if (rev) {
    if (z.x - z.y < 0.0) z.xy = z.yx;
    if (z.x - z.z < 0.0) z.xz = z.zx;
    if (z.y - z.z < 0.0) z.yz = z.zy;
  }
  z *= scale;
  if (do_off) z -= terms.xyz;
  if (do_rot) z = m * z;
  s.z = z;
  s.dr *= terms.w;
}

//--- instance
@prev(s);
fx_sierpinski3d_step(s, $normal, $reverse, s.i >= $offset_start && s.i < $offset_stop,
                     $rotation_enabled && s.i >= $rotation_start && s.i < $rotation_stop,
                     $rot, $scale, $terms);
//--- hoist
mat3 rot = fx_mb2_rotation($rotation);
vec4 terms = vec4($offset * ($scale - 1.0), abs($scale));
