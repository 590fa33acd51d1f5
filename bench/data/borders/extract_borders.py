# SPDX-License-Identifier: Apache-2.0
# Writes a country's largest polygon (outer ring, optionally its holes) from the Natural Earth GeoJSON, repaired until msum accepts it.
"""Usage: python3 extract_borders.py SOURCE.geojson MSUM A3 [A3 ...]

For each country code, writes A3-mainland.geojson (the largest polygon's outer ring) and
A3-holes.geojson (with its holes) into the current directory. The two-decimal rounding of the
source leaves repeated vertices, zero-width spikes, pinches and tiny self-crossings; after
dropping repeats and spikes (scripts/experiments/extract_country.py's repair), the file is checked
with `MSUM decompose FILE --method angle-bisector` and, while msum names a defect, repaired:
a hole with any defect is dropped; on the outer ring, a vertex that repeats an earlier one or two
edges that cross or touch cut the ring into two loops and the shorter loop is dropped; any other
named vertex is dropped. Coordinates are copied as the decimal text they are.
"""
import json
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "..", "scripts", "experiments"))
from extract_country import repair  # noqa: E402


def write(out, rings):
    body = ",".join("[" + ",".join(f"[{x},{y}]" for x, y in r) + "]" for r in rings)
    with open(out, "w", encoding="utf-8") as f:
        f.write('{"type":"Polygon","coordinates":[%s]}\n' % body)


def drop_shorter_loop(pts, a, b):
    """The ring pts meets itself between positions a < b: keep the longer of the two loops."""
    n = len(pts)
    if b - a <= n - (b - a):
        return pts[: a + 1] + pts[b + 1:]
    return pts[a + 1: b + 1]


def extract(polygon, with_holes, out, msum):
    rings = []
    for ring in polygon if with_holes else polygon[:1]:
        try:
            fixed = repair(ring)
        except IndexError:  # nothing left
            continue
        if len(fixed) >= 5:
            rings.append(fixed)
    while True:
        write(out, rings)
        check = subprocess.run([msum, "decompose", out, "--method", "angle-bisector", "-o", "/dev/null"],
                               capture_output=True, text=True)
        if check.returncode == 0:
            return rings
        found = re.search(r"ring (\d+), vertex (\d+): (.*)", check.stderr)
        if not found:
            raise SystemExit(f"{out}: cannot repair: {check.stderr.strip()}")
        ring, vertex, message = int(found.group(1)), int(found.group(2)), found.group(3)
        if ring > 0:
            del rings[ring]
            continue
        pts = rings[0][:-1]
        repeat = re.match(r"vertex \d+ repeats vertex (\d+)", message)
        meet = re.match(r"edge (\d+)-\d+ (?:crosses|touches) edge (\d+)-\d+", message)
        if repeat:
            pts = drop_shorter_loop(pts, *sorted((vertex, int(repeat.group(1)))))
        elif meet:
            pts = drop_shorter_loop(pts, *sorted((int(meet.group(1)), int(meet.group(2)))))
        else:
            del pts[vertex]
        rings[0] = repair(pts + [pts[0]])


def main(argv):
    if len(argv) < 4:
        sys.stderr.write(__doc__)
        return 2
    with open(argv[1], encoding="utf-8") as f:
        data = json.load(f, parse_float=str, parse_int=str)
    for code in argv[3:]:
        feature = next((f for f in data["features"] if f["properties"].get("A3") == code), None)
        if feature is None:
            print(f"extract_borders.py: no feature with A3 = {code}", file=sys.stderr)
            return 1
        geometry = feature["geometry"]
        polygons = geometry["coordinates"] if geometry["type"] == "MultiPolygon" else [geometry["coordinates"]]
        largest = max(polygons, key=lambda p: len(p[0]))
        for with_holes, suffix in ((False, "mainland"), (True, "holes")):
            out = f"{code}-{suffix}.geojson"
            rings = extract(largest, with_holes, out, argv[2])
            print(f"{out}: {sum(len(r) - 1 for r in rings)} vertices, {len(rings) - 1} holes", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
