/* fxnode
{"name": "huge", "category": "primitive", "output": "sdf", "params": [{"name": "r", "type": "float", "default": 1e400}]}
*/
//--- instance
return Sdf(length(p) - $r, vec4(0.0));
