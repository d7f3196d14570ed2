/* fxnode
{
  "name": "ifs_fold",
  "category": "fold",
  "output": "fold",
  "doc": "Mandelbulber's Kaleidoscopic IFS (formula 10): abs, up to 9 plane reflections, rotation, edge fold, z = scale z - offset (scale - 1); no + c.",
  "inputs": [
    {"name": "prev", "type": "fold", "optional": true, "doc": "The step that runs before this one (chain steps here)."}
  ],
  "params": [
    {"name": "scale", "type": "float", "default": 2.0, "min": -10.0, "max": 10.0, "doc": "Scale factor per iteration (MB2 IFS_scale)."},
    {"name": "offset", "type": "vec3", "default": [1.0, 0.0, 0.0], "min": -10.0, "max": 10.0, "doc": "IFS centre: z = scale z - offset (scale - 1) (MB2 IFS_offset)."},
    {"name": "abs_x", "type": "bool", "default": false, "doc": "Fold x to |x| first (MB2 IFS_abs_x)."},
    {"name": "abs_y", "type": "bool", "default": false, "doc": "Fold y to |y| first (MB2 IFS_abs_y)."},
    {"name": "abs_z", "type": "bool", "default": false, "doc": "Fold z to |z| first (MB2 IFS_abs_z)."},
    {"name": "menger_mode", "type": "bool", "default": false, "doc": "Menger sponge mode: z is offset only above the middle plane 0.5 offset.z (scale - 1), as in the Menger sponge (MB2 IFS_menger_sponge_mode)."},
    {"name": "rotation", "type": "vec3", "default": [0.0, 0.0, 0.0], "min": -360.0, "max": 360.0, "doc": "Rotation after the plane folds, about the IFS centre, degrees: gamma about x, then beta about y, then alpha about z (MB2 IFS_rotation alpha beta gamma; applied whatever IFS_rotation_enabled says)."},
    {"name": "edge_enabled", "type": "bool", "default": false, "doc": "Edge fold after the rotation: each component with edge > 0 becomes edge - |edge - z| (MB2 IFS_edge_enabled)."},
    {"name": "edge", "type": "vec3", "default": [0.0, 0.0, 0.0], "min": 0.0, "max": 10.0, "doc": "Edge fold positions per axis; 0 leaves that axis alone (MB2 IFS_edge)."},
    {"name": "enabled_0", "type": "bool", "default": false, "doc": "Use plane 0 (MB2 IFS_enabled_0)."},
    {"name": "direction_0", "type": "vec3", "default": [1.0, 0.0, 0.0], "min": -1.0, "max": 1.0, "doc": "Normal of plane 0 (normalised here; must not be zero; MB2 IFS_direction_0)."},
    {"name": "distance_0", "type": "float", "default": 0.0, "min": -10.0, "max": 10.0, "doc": "Plane 0 lies at dot(z, n) = distance; z on the negative side is reflected (MB2 IFS_distance_0)."},
    {"name": "intensity_0", "type": "float", "default": 1.0, "min": -10.0, "max": 10.0, "doc": "Reflection strength of plane 0: 1 a mirror, 0 none (MB2 IFS_intensity_0)."},
    {"name": "rotation_0", "type": "vec3", "default": [0.0, 0.0, 0.0], "fast_values": [[0.0, 0.0, 0.0]], "min": -360.0, "max": 360.0, "doc": "Rotation of z before plane 0 is folded, degrees, the same angles as rotation (MB2 IFS_rotations_0)."},
    {"name": "enabled_1", "type": "bool", "default": false, "doc": "Use plane 1 (MB2 IFS_enabled_1)."},
    {"name": "direction_1", "type": "vec3", "default": [1.0, 0.0, 0.0], "min": -1.0, "max": 1.0, "doc": "Normal of plane 1 (normalised here; must not be zero; MB2 IFS_direction_1)."},
    {"name": "distance_1", "type": "float", "default": 0.0, "min": -10.0, "max": 10.0, "doc": "Plane 1 lies at dot(z, n) = distance; z on the negative side is reflected (MB2 IFS_distance_1)."},
    {"name": "intensity_1", "type": "float", "default": 1.0, "min": -10.0, "max": 10.0, "doc": "Reflection strength of plane 1: 1 a mirror, 0 none (MB2 IFS_intensity_1)."},
    {"name": "rotation_1", "type": "vec3", "default": [0.0, 0.0, 0.0], "fast_values": [[0.0, 0.0, 0.0]], "min": -360.0, "max": 360.0, "doc": "Rotation of z before plane 1 is folded, degrees, the same angles as rotation (MB2 IFS_rotations_1)."},
    {"name": "enabled_2", "type": "bool", "default": false, "doc": "Use plane 2 (MB2 IFS_enabled_2)."},
    {"name": "direction_2", "type": "vec3", "default": [1.0, 0.0, 0.0], "min": -1.0, "max": 1.0, "doc": "Normal of plane 2 (normalised here; must not be zero; MB2 IFS_direction_2)."},
    {"name": "distance_2", "type": "float", "default": 0.0, "min": -10.0, "max": 10.0, "doc": "Plane 2 lies at dot(z, n) = distance; z on the negative side is reflected (MB2 IFS_distance_2)."},
    {"name": "intensity_2", "type": "float", "default": 1.0, "min": -10.0, "max": 10.0, "doc": "Reflection strength of plane 2: 1 a mirror, 0 none (MB2 IFS_intensity_2)."},
    {"name": "rotation_2", "type": "vec3", "default": [0.0, 0.0, 0.0], "fast_values": [[0.0, 0.0, 0.0]], "min": -360.0, "max": 360.0, "doc": "Rotation of z before plane 2 is folded, degrees, the same angles as rotation (MB2 IFS_rotations_2)."},
    {"name": "enabled_3", "type": "bool", "default": false, "doc": "Use plane 3 (MB2 IFS_enabled_3)."},
    {"name": "direction_3", "type": "vec3", "default": [1.0, 0.0, 0.0], "min": -1.0, "max": 1.0, "doc": "Normal of plane 3 (normalised here; must not be zero; MB2 IFS_direction_3)."},
    {"name": "distance_3", "type": "float", "default": 0.0, "min": -10.0, "max": 10.0, "doc": "Plane 3 lies at dot(z, n) = distance; z on the negative side is reflected (MB2 IFS_distance_3)."},
    {"name": "intensity_3", "type": "float", "default": 1.0, "min": -10.0, "max": 10.0, "doc": "Reflection strength of plane 3: 1 a mirror, 0 none (MB2 IFS_intensity_3)."},
    {"name": "rotation_3", "type": "vec3", "default": [0.0, 0.0, 0.0], "fast_values": [[0.0, 0.0, 0.0]], "min": -360.0, "max": 360.0, "doc": "Rotation of z before plane 3 is folded, degrees, the same angles as rotation (MB2 IFS_rotations_3)."},
    {"name": "enabled_4", "type": "bool", "default": false, "doc": "Use plane 4 (MB2 IFS_enabled_4)."},
    {"name": "direction_4", "type": "vec3", "default": [1.0, 0.0, 0.0], "min": -1.0, "max": 1.0, "doc": "Normal of plane 4 (normalised here; must not be zero; MB2 IFS_direction_4)."},
    {"name": "distance_4", "type": "float", "default": 0.0, "min": -10.0, "max": 10.0, "doc": "Plane 4 lies at dot(z, n) = distance; z on the negative side is reflected (MB2 IFS_distance_4)."},
    {"name": "intensity_4", "type": "float", "default": 1.0, "min": -10.0, "max": 10.0, "doc": "Reflection strength of plane 4: 1 a mirror, 0 none (MB2 IFS_intensity_4)."},
    {"name": "rotation_4", "type": "vec3", "default": [0.0, 0.0, 0.0], "fast_values": [[0.0, 0.0, 0.0]], "min": -360.0, "max": 360.0, "doc": "Rotation of z before plane 4 is folded, degrees, the same angles as rotation (MB2 IFS_rotations_4)."},
    {"name": "enabled_5", "type": "bool", "default": false, "doc": "Use plane 5 (MB2 IFS_enabled_5)."},
    {"name": "direction_5", "type": "vec3", "default": [1.0, 0.0, 0.0], "min": -1.0, "max": 1.0, "doc": "Normal of plane 5 (normalised here; must not be zero; MB2 IFS_direction_5)."},
    {"name": "distance_5", "type": "float", "default": 0.0, "min": -10.0, "max": 10.0, "doc": "Plane 5 lies at dot(z, n) = distance; z on the negative side is reflected (MB2 IFS_distance_5)."},
    {"name": "intensity_5", "type": "float", "default": 1.0, "min": -10.0, "max": 10.0, "doc": "Reflection strength of plane 5: 1 a mirror, 0 none (MB2 IFS_intensity_5)."},
    {"name": "rotation_5", "type": "vec3", "default": [0.0, 0.0, 0.0], "fast_values": [[0.0, 0.0, 0.0]], "min": -360.0, "max": 360.0, "doc": "Rotation of z before plane 5 is folded, degrees, the same angles as rotation (MB2 IFS_rotations_5)."},
    {"name": "enabled_6", "type": "bool", "default": false, "doc": "Use plane 6 (MB2 IFS_enabled_6)."},
    {"name": "direction_6", "type": "vec3", "default": [1.0, 0.0, 0.0], "min": -1.0, "max": 1.0, "doc": "Normal of plane 6 (normalised here; must not be zero; MB2 IFS_direction_6)."},
    {"name": "distance_6", "type": "float", "default": 0.0, "min": -10.0, "max": 10.0, "doc": "Plane 6 lies at dot(z, n) = distance; z on the negative side is reflected (MB2 IFS_distance_6)."},
    {"name": "intensity_6", "type": "float", "default": 1.0, "min": -10.0, "max": 10.0, "doc": "Reflection strength of plane 6: 1 a mirror, 0 none (MB2 IFS_intensity_6)."},
    {"name": "rotation_6", "type": "vec3", "default": [0.0, 0.0, 0.0], "fast_values": [[0.0, 0.0, 0.0]], "min": -360.0, "max": 360.0, "doc": "Rotation of z before plane 6 is folded, degrees, the same angles as rotation (MB2 IFS_rotations_6)."},
    {"name": "enabled_7", "type": "bool", "default": false, "doc": "Use plane 7 (MB2 IFS_enabled_7)."},
    {"name": "direction_7", "type": "vec3", "default": [1.0, 0.0, 0.0], "min": -1.0, "max": 1.0, "doc": "Normal of plane 7 (normalised here; must not be zero; MB2 IFS_direction_7)."},
    {"name": "distance_7", "type": "float", "default": 0.0, "min": -10.0, "max": 10.0, "doc": "Plane 7 lies at dot(z, n) = distance; z on the negative side is reflected (MB2 IFS_distance_7)."},
    {"name": "intensity_7", "type": "float", "default": 1.0, "min": -10.0, "max": 10.0, "doc": "Reflection strength of plane 7: 1 a mirror, 0 none (MB2 IFS_intensity_7)."},
    {"name": "rotation_7", "type": "vec3", "default": [0.0, 0.0, 0.0], "fast_values": [[0.0, 0.0, 0.0]], "min": -360.0, "max": 360.0, "doc": "Rotation of z before plane 7 is folded, degrees, the same angles as rotation (MB2 IFS_rotations_7)."},
    {"name": "enabled_8", "type": "bool", "default": false, "doc": "Use plane 8 (MB2 IFS_enabled_8)."},
    {"name": "direction_8", "type": "vec3", "default": [1.0, 0.0, 0.0], "min": -1.0, "max": 1.0, "doc": "Normal of plane 8 (normalised here; must not be zero; MB2 IFS_direction_8)."},
    {"name": "distance_8", "type": "float", "default": 0.0, "min": -10.0, "max": 10.0, "doc": "Plane 8 lies at dot(z, n) = distance; z on the negative side is reflected (MB2 IFS_distance_8)."},
    {"name": "intensity_8", "type": "float", "default": 1.0, "min": -10.0, "max": 10.0, "doc": "Reflection strength of plane 8: 1 a mirror, 0 none (MB2 IFS_intensity_8)."},
    {"name": "rotation_8", "type": "vec3", "default": [0.0, 0.0, 0.0], "fast_values": [[0.0, 0.0, 0.0]], "min": -360.0, "max": 360.0, "doc": "Rotation of z before plane 8 is folded, degrees, the same angles as rotation (MB2 IFS_rotations_8)."}
  ]
}
*/
// One plane of the kaleidoscope: rotate, then reflect z across dot(z, n) = d (scaled by k) when
// it lies on the negative side. n.w > 0.5 enables the plane.
void fx_ifs_fold_plane(inout vec3 z, vec4 n, float d, float k, mat3 m) {
  if (n.w < 0.5) return;
  z = m * z;
  float t = dot(z, n.xyz) - d;
  if (t < 0.0) z -= (2.0 * t * k) * n.xyz;
}

// The iteration after the planes: the main rotation about the IFS centre `off`, the edge fold,
// scale and offset. terms.xyz: offset (scale - 1); terms.w |scale|.
void fx_ifs_fold_finish(inout FoldState s, vec3 off, mat3 m, bool edge_on, vec3 edge, bool menger,
                        float scale, vec4 terms) {
  vec3 z = s.z;
  z = m * (z - off) + off;
  if (edge_on) {
    vec3 e = edge - abs(edge - z);
    z = mix(z, e, step(1e-30, edge));
  }
  z *= scale;
  if (menger) {
    z.xy -= terms.xy;
    if (z.z > 0.5 * terms.z) z.z -= terms.z;
  } else {
    z -= terms.xyz;
  }
  s.z = z;
  s.dr *= terms.w;
}

//--- instance
@prev(s);
// Plane normals, rotations and the scale-offset terms are hoisted: built once per pixel.
vec3 z = s.z;
z = mix(z, abs(z), $abs_mask);
fx_ifs_fold_plane(z, $n0, $distance_0, $intensity_0, $m0);
fx_ifs_fold_plane(z, $n1, $distance_1, $intensity_1, $m1);
fx_ifs_fold_plane(z, $n2, $distance_2, $intensity_2, $m2);
fx_ifs_fold_plane(z, $n3, $distance_3, $intensity_3, $m3);
fx_ifs_fold_plane(z, $n4, $distance_4, $intensity_4, $m4);
fx_ifs_fold_plane(z, $n5, $distance_5, $intensity_5, $m5);
fx_ifs_fold_plane(z, $n6, $distance_6, $intensity_6, $m6);
fx_ifs_fold_plane(z, $n7, $distance_7, $intensity_7, $m7);
fx_ifs_fold_plane(z, $n8, $distance_8, $intensity_8, $m8);
s.z = z;
fx_ifs_fold_finish(s, $offset, $main_rotation, $edge_enabled, $edge, $menger_mode, $scale, $terms);
//--- hoist
vec3 abs_mask = vec3($abs_x ? 1.0 : 0.0, $abs_y ? 1.0 : 0.0, $abs_z ? 1.0 : 0.0);
mat3 main_rotation = fx_mb2_rotation($rotation);
vec4 terms = vec4($offset * ($scale - 1.0), abs($scale));
vec4 n0 = vec4(normalize($direction_0), $enabled_0 ? 1.0 : 0.0);
mat3 m0 = fx_mb2_rotation($rotation_0);
vec4 n1 = vec4(normalize($direction_1), $enabled_1 ? 1.0 : 0.0);
mat3 m1 = fx_mb2_rotation($rotation_1);
vec4 n2 = vec4(normalize($direction_2), $enabled_2 ? 1.0 : 0.0);
mat3 m2 = fx_mb2_rotation($rotation_2);
vec4 n3 = vec4(normalize($direction_3), $enabled_3 ? 1.0 : 0.0);
mat3 m3 = fx_mb2_rotation($rotation_3);
vec4 n4 = vec4(normalize($direction_4), $enabled_4 ? 1.0 : 0.0);
mat3 m4 = fx_mb2_rotation($rotation_4);
vec4 n5 = vec4(normalize($direction_5), $enabled_5 ? 1.0 : 0.0);
mat3 m5 = fx_mb2_rotation($rotation_5);
vec4 n6 = vec4(normalize($direction_6), $enabled_6 ? 1.0 : 0.0);
mat3 m6 = fx_mb2_rotation($rotation_6);
vec4 n7 = vec4(normalize($direction_7), $enabled_7 ? 1.0 : 0.0);
mat3 m7 = fx_mb2_rotation($rotation_7);
vec4 n8 = vec4(normalize($direction_8), $enabled_8 ? 1.0 : 0.0);
mat3 m8 = fx_mb2_rotation($rotation_8);
