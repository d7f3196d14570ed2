/* fxnode
{
  "name": "mandelbox_fold",
  "category": "fold",
  "output": "fold",
  "doc": "Mandelbulber2's Mandelbox iteration without the + c: box fold (limit, fold value; optionally each of the six planes turned), sphere fold about an offset, main rotation, z *= scale. Follow it with add_c or scale_offset add_c at scale 1.",
  "inputs": [
    {"name": "prev", "type": "fold", "optional": true, "doc": "The step that runs before this one (chain steps here)."}
  ],
  "params": [
    {"name": "scale", "type": "float", "default": 2.0, "min": -8.0, "max": 8.0, "doc": "Scale (mandelbox_scale)."},
    {"name": "limit", "type": "float", "default": 1.0, "min": 0.0, "max": 8.0, "doc": "Box folding limit (mandelbox_folding_limit)."},
    {"name": "fold_value", "type": "float", "default": 2.0, "min": -8.0, "max": 8.0, "doc": "Box folding value: beyond +-limit a component becomes +-fold_value - it (mandelbox_folding_value; 2 limit is the plain box fold)."},
    {"name": "min_radius", "type": "float", "default": 0.5, "min": 0.0001, "max": 8.0, "doc": "Sphere fold inner radius, not squared (mandelbox_folding_min_radius)."},
    {"name": "fixed_radius", "type": "float", "default": 1.0, "min": 0.0001, "max": 8.0, "doc": "Sphere fold outer radius, not squared (mandelbox_folding_fixed_radius)."},
    {"name": "sphere_offset", "type": "vec3", "default": [0.0, 0.0, 0.0], "min": -8.0, "max": 8.0, "doc": "Centre of the sphere fold (mandelbox_offset)."},
    {"name": "main_rotation", "type": "bool", "default": false, "doc": "Turn z by main_angles after the sphere fold (mandelbox_main_rotation_enabled)."},
    {"name": "main_angles", "type": "vec3", "default": [0.0, 0.0, 0.0], "min": -360.0, "max": 360.0, "doc": "Main rotation alpha, beta, gamma in degrees (mandelbox_rotation_main): the Kaleidoscopic IFS's convention, not checked against Mandelbulber2's Mandelbox."},
    {"name": "plane_rotations", "type": "bool", "default": false, "doc": "Fold across turned planes (mandelbox_rotations_enabled)."},
    {"name": "pos_x", "type": "vec3", "default": [0.0, 0.0, 0.0], "min": -360.0, "max": 360.0, "doc": "Turn of the +x plane, degrees (mandelbox_rotation_pos_1)."},
    {"name": "neg_x", "type": "vec3", "default": [0.0, 0.0, 0.0], "min": -360.0, "max": 360.0, "doc": "Turn of the -x plane, degrees (mandelbox_rotation_neg_1)."},
    {"name": "pos_y", "type": "vec3", "default": [0.0, 0.0, 0.0], "min": -360.0, "max": 360.0, "doc": "Turn of the +y plane, degrees (mandelbox_rotation_pos_2)."},
    {"name": "neg_y", "type": "vec3", "default": [0.0, 0.0, 0.0], "min": -360.0, "max": 360.0, "doc": "Turn of the -y plane, degrees (mandelbox_rotation_neg_2)."},
    {"name": "pos_z", "type": "vec3", "default": [0.0, 0.0, 0.0], "min": -360.0, "max": 360.0, "doc": "Turn of the +z plane, degrees (mandelbox_rotation_pos_3)."},
    {"name": "neg_z", "type": "vec3", "default": [0.0, 0.0, 0.0], "min": -360.0, "max": 360.0, "doc": "Turn of the -z plane, degrees (mandelbox_rotation_neg_3)."}
  ]
}
*/
// One component folded across a turned plane: in the frame m, a component beyond the limit on
// the side `sgn` is reflected to sgn * value - it, and z turned back.
vec3 fx_mandelbox_fold_plane(vec3 z, mat3 m, int axis, float sgn, float limit, float value) {
  vec3 q = m * z;
  if (q[axis] * sgn > limit) {
    q[axis] = sgn * value - q[axis];
    z = transpose(m) * q;
  }
  return z;
}

//--- instance
@prev(s);
if ($plane_rotations) {
  s.z = fx_mandelbox_fold_plane(s.z, $m_px, 0, 1.0, $limit, $fold_value);
  s.z = fx_mandelbox_fold_plane(s.z, $m_nx, 0, -1.0, $limit, $fold_value);
  s.z = fx_mandelbox_fold_plane(s.z, $m_py, 1, 1.0, $limit, $fold_value);
  s.z = fx_mandelbox_fold_plane(s.z, $m_ny, 1, -1.0, $limit, $fold_value);
  s.z = fx_mandelbox_fold_plane(s.z, $m_pz, 2, 1.0, $limit, $fold_value);
  s.z = fx_mandelbox_fold_plane(s.z, $m_nz, 2, -1.0, $limit, $fold_value);
} else {
  vec3 z = s.z;
  s.z = mix(z, sign(z) * $fold_value - z, step(vec3($limit), abs(z)) * (1.0 - step(abs(z), vec3($limit))));
}
s.z -= $sphere_offset;
fx_fold_sphere(s, $min_r2, $fixed_r2, $inner);
s.z += $sphere_offset;
if ($main_rotation) s.z = $m_main * s.z;
s.z *= $scale;
s.dr *= abs($scale);
//--- hoist
float min_r2 = $min_radius * $min_radius;
float fixed_r2 = $fixed_radius * $fixed_radius;
float inner = ($fixed_radius * $fixed_radius) / ($min_radius * $min_radius);
mat3 m_main = fx_mb2_rotation($main_angles);
mat3 m_px = fx_mb2_rotation($pos_x);
mat3 m_nx = fx_mb2_rotation($neg_x);
mat3 m_py = fx_mb2_rotation($pos_y);
mat3 m_ny = fx_mb2_rotation($neg_y);
mat3 m_pz = fx_mb2_rotation($pos_z);
mat3 m_nz = fx_mb2_rotation($neg_z);
