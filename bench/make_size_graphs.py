#!/usr/bin/env python3
"""Writes the large graphs of docs/PERFORMANCE.md ("Graph size"):

  make_size_graphs.py chain N OUT.json    a sphere followed by N-1 space transforms (translate
                                          and rotate in turn, each undoing half of the last),
                                          then the render node: N sdf nodes in one chain
  make_size_graphs.py union N OUT.json    N spheres joined by a balanced tree of unions
  make_size_graphs.py track KEYS OUT.json one sphere whose radius carries a track of KEYS keys

The graphs are valid and draw a sphere (or a row of them), so `check`, `compile` and `render`
of them measure the generator and glslang, not a broken scene.
"""
import json
import math
import sys


def base_graph(title):
    return {
        "format": "fxplorer-graph",
        "version": 1,
        "title": title,
        "output": "render",
        "nodes": [],
        "links": [],
    }


def render_node():
    return {"id": "render", "type": "render", "position": [0, 0],
            "params": {"camera_position": [0.0, 0.0, -4.0], "camera_target": [0.0, 0.0, 0.0]}}


def chain(n):
    g = base_graph("chain of %d sdf nodes" % n)
    g["nodes"].append({"id": "s0", "type": "sphere", "position": [0, 0], "params": {"radius": 1.0}})
    for k in range(1, n):
        if k % 2:
            node = {"type": "translate", "params": {"offset": [0.001 * (1 if k % 4 == 1 else -1), 0.0, 0.0]}}
        else:
            node = {"type": "rotate", "params": {"axis": [0.0, 1.0, 0.0], "angle": 1.0 if k % 4 == 2 else -1.0}}
        node["id"] = "s%d" % k
        node["position"] = [0, 0]
        g["nodes"].append(node)
        g["links"].append({"from": "s%d.out" % (k - 1), "to": "s%d.in" % k})
    g["nodes"].append(render_node())
    g["links"].append({"from": "s%d.out" % (n - 1), "to": "render.scene"})
    return g


def union(n):
    g = base_graph("union tree of %d spheres" % n)
    level = []
    for k in range(n):
        x = (k - (n - 1) / 2.0) * 2.0 / max(n, 1)
        g["nodes"].append({"id": "b%d" % k, "type": "sphere", "position": [0, 0], "params": {"radius": max(0.001, 0.8 / n)}})
        g["nodes"].append({"id": "t%d" % k, "type": "translate", "position": [0, 0], "params": {"offset": [x, 0.0, 0.0]}})
        g["links"].append({"from": "b%d.out" % k, "to": "t%d.in" % k})
        level.append("t%d" % k)
    u = 0
    while len(level) > 1:
        nxt = []
        for i in range(0, len(level) - 1, 2):
            uid = "u%d" % u
            u += 1
            g["nodes"].append({"id": uid, "type": "union", "position": [0, 0], "params": {}})
            g["links"].append({"from": level[i] + ".out", "to": uid + ".a"})
            g["links"].append({"from": level[i + 1] + ".out", "to": uid + ".b"})
            nxt.append(uid)
        if len(level) % 2:
            nxt.append(level[-1])
        level = nxt
    g["nodes"].append(render_node())
    g["links"].append({"from": level[0] + ".out", "to": "render.scene"})
    return g


def track(keys):
    g = base_graph("sphere with a %d-key track" % keys)
    g["nodes"].append({"id": "ball", "type": "sphere", "position": [0, 0], "params": {"radius": 1.0}})
    g["nodes"].append(render_node())
    g["links"].append({"from": "ball.out", "to": "render.scene"})
    duration = 60.0
    interpolations = ["smooth", "linear", "ease", "step"]
    g["animation"] = {"duration": duration, "fps": 30, "tracks": [{"param": "ball.radius", "keys": [
        {"time": duration * k / keys, "value": round(1.0 + 0.5 * math.sin(k * 0.37), 6),
         "interpolation": interpolations[(k // 7) % 4]}
        for k in range(keys)]}]}
    return g


def main():
    if len(sys.argv) != 4 or sys.argv[1] not in ("chain", "union", "track"):
        sys.exit(__doc__)
    n = int(sys.argv[2])
    if n < 1:
        sys.exit("N must be at least 1")
    graph = {"chain": chain, "union": union, "track": track}[sys.argv[1]](n)
    with open(sys.argv[3], "w") as f:
        json.dump(graph, f, separators=(",", ":"))


if __name__ == "__main__":
    main()
