/* fxnode
{
  "name": "solid_color",
  "category": "color",
  "output": "color",
  "doc": "One colour everywhere (the seed's silhouette white, or a plain material).",
  "params": [
    {"name": "color", "type": "color", "default": [0.8, 0.8, 0.8], "min": 0.0, "max": 1.0, "doc": "The colour."}
  ]
}
*/
//--- instance
return $color;
