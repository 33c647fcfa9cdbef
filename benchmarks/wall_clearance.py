#!/usr/bin/python3
"""How close a 3D run's membranes come to the floor y = 0.

    benchmarks/wall_clearance.py OUTPUT_DIR [--every N]

reads OUTPUT_DIR/membranes.pvd and each membrane file it lists (written every
`simulation control/output interval` steps) and prints, per file, the time
(in the .pvd's unit: ms in physical mode), the lowest vertex's height y_min
and index, how many vertices lie below the floor, and whether the lowest one
carries a bond force; then the lowest y_min of the run and when. A negative
y_min means the membrane crossed the wall, which cellfront's model (no wall
repulsion) does not prevent (doc/detachment_3d.md, "The membrane and the
wall"). --every N prints every Nth file only (the summary uses all).
"""
import argparse
import os
import re
import sys


def data_array(text, name):
    """The values of the DataArray `name` (or of <Points> for None)."""
    if name is None:
        match = re.search(r"<Points>\s*<DataArray[^>]*>(.*?)</DataArray>", text, re.S)
    else:
        match = re.search(r'Name="%s"[^>]*>(.*?)</DataArray>' % re.escape(name), text, re.S)
    if match is None:
        return None
    return [float(x) for x in match.group(1).split()]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("output_dir")
    parser.add_argument("--every", type=int, default=1)
    args = parser.parse_args()

    pvd = os.path.join(args.output_dir, "membranes.pvd")
    if not os.path.isfile(pvd):
        sys.exit("wall_clearance.py: error: no %s (run with an output interval > 0)" % pvd)
    entries = re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', open(pvd).read())
    if not entries:
        sys.exit("wall_clearance.py: error: %s lists no files" % pvd)

    lowest = None
    print("time  y_min  vertex  below_floor  bonded")
    for n, (time, name) in enumerate(entries):
        text = open(os.path.join(args.output_dir, name)).read()
        points = data_array(text, None)
        if points is None or len(points) % 3:
            sys.exit("wall_clearance.py: error: %s has no readable ASCII points" % name)
        heights = points[1::3]
        vertex = min(range(len(heights)), key=lambda i: heights[i])
        adhesion = data_array(text, "adhesion force") or []
        bonded = any(abs(x) > 0 for x in adhesion[3 * vertex:3 * vertex + 3])
        below = sum(1 for y in heights if y < 0)
        if lowest is None or heights[vertex] < lowest[1]:
            lowest = (float(time), heights[vertex])
        if n % args.every == 0 or n == len(entries) - 1:
            print("%.4g  %.4f  %d  %d  %s" % (float(time), heights[vertex], vertex, below,
                                               "yes" if bonded else "no"))
    print("lowest vertex of the run: y = %.4f at t = %.4g (%d files)"
          % (lowest[1], lowest[0], len(entries)))


if __name__ == "__main__":
    main()
