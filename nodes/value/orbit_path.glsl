/* fxnode
{
  "name": "orbit_path",
  "category": "value",
  "output": "vec3",
  "doc": "A point circling a centre about the y axis over time: link it to the camera position for a turntable.",
  "params": [
    {"name": "center", "type": "vec3", "default": [0.0, 0.0, 0.0], "min": -1000.0, "max": 1000.0, "doc": "Centre of the circle."},
    {"name": "radius", "type": "float", "default": 3.0, "min": 0.0, "max": 1000.0, "doc": "Radius of the circle."},
    {"name": "height", "type": "float", "default": 1.0, "min": -1000.0, "max": 1000.0, "doc": "Height above the centre."},
    {"name": "speed", "type": "float", "default": 20.0, "min": -360.0, "max": 360.0, "doc": "Degrees per second."},
    {"name": "angle", "type": "float", "default": -90.0, "min": -360.0, "max": 360.0, "doc": "Angle at time 0, degrees (-90: on the -z side)."}
  ]
}
*/
//--- instance
float a = radians($angle + $speed * fx_time);
return $center + vec3($radius * cos(a), $height, $radius * sin(a));
