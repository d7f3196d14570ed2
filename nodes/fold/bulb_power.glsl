/* fxnode
{
  "name": "bulb_power",
  "category": "fold",
  "output": "fold",
  "doc": "Mandelbulb power step: the triplex z^n with dr = n r^(n-1) dr (follow with scale_offset add_c, scale 1).",
  "inputs": [
    {"name": "prev", "type": "fold", "optional": true, "doc": "The step that runs before this one (chain steps here)."}
  ],
  "params": [
    {"name": "power", "type": "float", "default": 8.0, "fast_values": [8.0], "min": 1.0, "max": 16.0, "doc": "Exponent of the triplex power."}
  ]
}
*/
//--- instance
@prev(s);
fx_fold_bulb(s, $power);
