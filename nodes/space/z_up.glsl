/* fxnode
{
  "name": "z_up",
  "category": "space",
  "output": "sdf",
  "bound": "fx_bound_z_up(@in.bound)",
  "doc": "Evaluates its input in a z-up, right-handed frame (Mandelbulber2's, Blender's): the point (x, y, z) here is (x, z, y) there, so a formula written z up stands upright.",
  "inputs": [
    {"name": "in", "type": "sdf", "doc": "The field, written in the z-up frame."}
  ]
}
*/
//--- instance
// Swapping two axes is a mirror: it turns the right-handed z-up frame into fxplorer's left-handed
// y-up one, so nothing is drawn mirrored, and it keeps distances, so the estimate stays exact.
return @in(p.xzy);
