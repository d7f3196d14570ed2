/* fxnode
{
  "name": "normal_color",
  "category": "color",
  "output": "color",
  "doc": "The surface normal as a colour (0.5 + 0.5 n): a quick look at a field's shape.",
  "params": []
}
*/
//--- instance
return 0.5 + 0.5 * s.n;
