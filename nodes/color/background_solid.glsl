/* fxnode
{
  "name": "background_solid",
  "category": "color",
  "output": "color",
  "doc": "A plain background colour for rays that miss (the seed's background, report 3.5.5).",
  "params": [
    {"name": "color", "type": "color", "default": [0.08, 0.09, 0.12], "min": 0.0, "max": 1.0, "doc": "The colour."}
  ]
}
*/
//--- instance
return $color;
