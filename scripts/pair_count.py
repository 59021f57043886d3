#!/usr/bin/env python3
"""Counts the neighbours of every fluid particle of an ASCII VTU frame of `sph run`
(`output: (vtu: Ascii)`): the fluid and wall particles within the cut-off `r < 2h`, through a
grid of cells of side 2h. Prints the pairs a fluid particle, and how many of them are walls.

    scripts/pair_count.py FRAME.vtu H DIMENSION

docs/performance.md, "Roofline", quotes its output. Plain Python, no packages.
"""
import collections
import math
import re
import sys

path, h, dim = sys.argv[1], float(sys.argv[2]), int(sys.argv[3])
text = open(path).read()


def array(name):
    m = re.search(r'<DataArray[^>]*Name="%s"[^>]*>(.*?)</DataArray>' % name, text, re.S)
    if m is None:
        sys.exit(f"{path}: no ASCII DataArray named {name}")
    return m.group(1).split()


coords = list(map(float, array("Points")))
pos = [coords[3 * i : 3 * i + 3] for i in range(len(coords) // 3)]
kind = array("Kind")
fluid = [i for i in range(len(pos)) if kind[i] == "0"]
cut = 2.0 * h
cut2 = cut * cut
cells = collections.defaultdict(list)


def cell(p):
    return tuple(int(math.floor(x / cut)) for x in p)


for i, p in enumerate(pos):
    cells[cell(p)].append(i)
# in 2D the points are (x, z, 0): the third axis has one cell
window = [range(-1, 2)] * 3 if dim == 3 else [range(-1, 2), range(-1, 2), [0]]
pairs = wall_pairs = 0
for a in fluid:
    pa = pos[a]
    ca = cell(pa)
    for dx in window[0]:
        for dy in window[1]:
            for dz in window[2]:
                for b in cells.get((ca[0] + dx, ca[1] + dy, ca[2] + dz), ()):
                    if b == a:
                        continue
                    pb = pos[b]
                    r2 = sum((pa[k] - pb[k]) ** 2 for k in range(3))
                    if r2 < cut2:
                        pairs += 1
                        wall_pairs += kind[b] != "0"
n = len(fluid)
print(
    f"{n} fluid of {len(pos)} particles: {pairs} pairs, {pairs / n:.2f} a fluid particle "
    f"({wall_pairs / n:.2f} of them walls)"
)
