#!/usr/bin/env python3
"""Writes the bundled sample scenes into samples/. Run from the repository root.

The scenes are committed; this script documents how the generated ones were made and
regenerates them exactly."""
import json, math, os

OUT = os.path.join(os.path.dirname(__file__), "..", "samples")


def write(name, scene):
    scene = {"format": "catoptric-scene/1", **scene}
    with open(os.path.join(OUT, name), "w") as f:
        json.dump(scene, f, indent=2)
        f.write("\n")


def r(v, n=6):
    return [round(x, n) for x in v]


write("two-spheres.json", {
    "camera": {"projection": "perspective", "eye": [0, 0, 10], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 40},
    "image": {"width": 1024, "height": 768},
    "background": [0, 0, 0], "max_depth": 3, "shading": "flat",
    "spheres": [
        {"name": "A", "center": [-1.2, 0, 0], "radius": 1.0, "color": [0.8, 0.2, 0.2], "reflectance": 0.6},
        {"name": "B", "center": [1.3, 0.2, -0.5], "radius": 0.9, "color": [0.2, 0.3, 0.9], "reflectance": 0.5},
    ],
})

# Plate 1 without the enclosing concave mirror: four balls around a fifth, all mirrors.
five = [{"name": "C", "center": [0, 0, 0], "radius": 1.0, "color": [0.25, 0.25, 0.25], "reflectance": 0.7}]
cols = [[0.7, 0.15, 0.1], [0.1, 0.55, 0.15], [0.15, 0.2, 0.75], [0.7, 0.6, 0.1]]
for k, name in enumerate("NESW"):
    a = math.pi / 4 + k * math.pi / 2
    five.append({"name": name, "center": r([2.1 * math.cos(a), 2.1 * math.sin(a), -0.4]), "radius": 0.85,
                 "color": cols[k], "reflectance": 0.6})
write("five-balls.json", {
    "camera": {"eye": [0, -1.5, 9], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 38},
    "image": {"width": 512, "height": 512}, "background": [0.05, 0.05, 0.08], "max_depth": 4,
    "spheres": five,
})

# Plate 2: a kaleidoscope. Three near-touching mirrors in a ring and a fourth behind them,
# seen along the ring's axis so the mirrors reflect each other many times.
kal = []
ring_cols = [[0.35, 0.06, 0.05], [0.05, 0.3, 0.08], [0.06, 0.08, 0.38]]
for k in range(3):
    a = math.pi / 2 + k * 2 * math.pi / 3
    kal.append({"name": f"K{k + 1}", "center": r([1.2 * math.cos(a), 1.2 * math.sin(a), 0.0]), "radius": 1.0,
                "color": ring_cols[k], "reflectance": 0.88})
kal.append({"name": "K4", "center": [0.0, 0.0, -2.2], "radius": 1.0, "color": [0.4, 0.35, 0.05], "reflectance": 0.88})
write("kaleidoscope.json", {
    "camera": {"eye": [0.15, 0.1, 6.0], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 36},
    "image": {"width": 512, "height": 512}, "background": [0.55, 0.6, 0.7], "max_depth": 6,
    "spheres": kal,
})

# Ball-and-stick decane, C10H22: atoms, and each bond drawn as a chain of small beads.
atoms, bonds = [], []
cc, ch = 1.54, 1.09
half = math.radians(109.5) / 2
for i in range(10):
    atoms.append(("C", [i * cc * math.sin(half), (0.5 if i % 2 else -0.5) * cc * math.cos(half) * 2 * 0.5, 0.0]))
for i in range(9):
    bonds.append((i, i + 1))
for i in range(10):
    x, y, z = atoms[i][1]
    side = 1 if i % 2 else -1
    dirs = [[0, side * 0.45, 0.9], [0, side * 0.45, -0.9]]
    if i in (0, 9):
        dirs.append([(-1 if i == 0 else 1) * 0.95, side * 0.3, 0.0])
    for d in dirs:
        n = math.sqrt(sum(t * t for t in d))
        atoms.append(("H", [x + ch * d[0] / n, y + ch * d[1] / n, z + ch * d[2] / n]))
        bonds.append((i, len(atoms) - 1))
radius = {"C": 0.38, "H": 0.24}
colour = {"C": [0.22, 0.22, 0.25], "H": [0.72, 0.72, 0.72]}
mol = []
for k, (el, p) in enumerate(atoms):
    mol.append({"name": f"{el}{k}", "center": r(p), "radius": radius[el], "color": colour[el], "reflectance": 0.25})
bead = 0
for a, b in bonds:
    pa, pb = atoms[a][1], atoms[b][1]
    ra, rb = radius[atoms[a][0]], radius[atoms[b][0]]
    d = math.dist(pa, pb)
    # beads between the atom surfaces, evenly spaced, never touching their neighbours
    gap = d - ra - rb
    nb = max(1, int(gap / 0.22))
    for j in range(nb):
        t = (ra + (j + 0.5) * gap / nb) / d
        mol.append({"name": f"b{bead}", "center": r([pa[q] + t * (pb[q] - pa[q]) for q in range(3)]),
                    "radius": round(min(0.07, 0.45 * gap / nb), 4), "color": [0.55, 0.5, 0.45], "reflectance": 0.2})
        bead += 1
cx = sum(s["center"][0] for s in mol[:len(atoms)]) / len(atoms)
write("molecule.json", {
    "camera": {"eye": [cx + 1.5, -5.0, 8.0], "look_at": [cx, 0, 0], "up": [0, 1, 0], "fov_deg": 52},
    "image": {"width": 1024, "height": 640}, "background": [0.1, 0.1, 0.13], "max_depth": 3,
    "spheres": mol,
})

write("orthographic.json", {
    "camera": {"projection": "orthographic", "eye": [0, 0, 10], "look_at": [0, 0, 0], "up": [0, 1, 0], "height": 6},
    "image": {"width": 600, "height": 400}, "background": [0.1, 0.1, 0.1], "max_depth": 3,
    "spheres": [
        {"name": "L", "center": [-2.2, -0.3, 0], "radius": 1.2, "color": [0.7, 0.3, 0.1], "reflectance": 0.5},
        {"name": "M", "center": [0.3, 0.4, -1.0], "radius": 1.0, "color": [0.1, 0.6, 0.3], "reflectance": 0.5},
        {"name": "R", "center": [2.4, -0.2, 0.3], "radius": 0.9, "color": [0.2, 0.3, 0.8], "reflectance": 0.5},
    ],
})

write("phong-pair.json", {
    "camera": {"eye": [0, 1, 9], "look_at": [0, 0, 0], "fov_deg": 35},
    "image": {"width": 640, "height": 480}, "background": [0.02, 0.02, 0.05], "max_depth": 3,
    "shading": "phong", "ambient": 0.1,
    "lights": [{"direction": [1, 2, 3], "color": [0.9, 0.9, 0.85]}, {"direction": [-2, 0.5, 1], "color": [0.2, 0.2, 0.3]}],
    "spheres": [
        {"name": "A", "center": [-1.15, 0, 0], "radius": 1.0, "color": [0.8, 0.25, 0.2], "reflectance": 0.5,
         "diffuse": 0.8, "specular": 0.6, "shininess": 40},
        {"name": "B", "center": [1.2, -0.1, -0.6], "radius": 1.0, "color": [0.2, 0.35, 0.85], "reflectance": 0.5,
         "diffuse": 0.8, "specular": 0.6, "shininess": 40},
    ],
})
# The thesis painter's order's failure case (docs/mpa.md): Q's centre is farther from the big mirror
# M's centre than P's, yet every mirror ray of their overlap meets Q first.
write("thesis-order-failure.json", {
    "camera": {"eye": [0, 2, 8], "look_at": [0, 0, -24], "fov_deg": 16},
    "image": {"width": 256, "height": 256}, "background": [0, 0, 0], "max_depth": 1,
    "spheres": [
        {"name": "M", "center": [0, -20, -25], "radius": 20, "color": [0.05, 0.05, 0.05], "reflectance": 0.9},
        {"name": "Q", "center": [0, 3.2, -22], "radius": 3, "color": [0.9, 0.25, 0.1], "reflectance": 0},
        {"name": "P", "center": [0, 2.5, -29], "radius": 2.5, "color": [0.1, 0.5, 0.95], "reflectance": 0},
    ],
})
print("samples written")
