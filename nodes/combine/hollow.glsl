/* fxnode
{
  "name": "hollow",
  "category": "combine",
  "output": "sdf",
  "doc": "Hollows a field into a thin shell around its surface (|d| - thickness): solid seen from outside, a room seen from inside (Mandelbulber2's 'empty inside').",
  "inputs": [
    {"name": "in", "type": "sdf", "doc": "The field to hollow."}
  ],
  "params": [
    {"name": "thickness", "type": "float", "default": 0.0, "min": 0.0, "max": 10.0, "doc": "Half the wall thickness (0: a wall of no thickness, as Mandelbulber2's)."}
  ]
}
*/
//--- instance
Sdf a = @in(p);
a.d = abs(a.d) - $thickness;
return a;
