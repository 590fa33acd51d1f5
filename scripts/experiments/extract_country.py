# SPDX-License-Identifier: Apache-2.0
# Writes the largest outer ring of one country of the Natural Earth GeoJSON (holes and spikes dropped) as a GeoJSON Polygon.
"""Usage: python3 extract_country.py SOURCE.geojson A3 OUT.geojson [MSUM]

The experiments sum one simple polygon per country, as the paper did; the 10 km Natural Earth set
gives countries as MultiPolygons (islands) whose largest ring may carry small holes. Coordinates
are copied as the decimal text they are (json keeps them as written via parse_float=str). With
MSUM (the msum binary), a vertex that msum's validation names (an edge touching another) is dropped
and the ring checked again, until msum accepts it.
"""
import json
import re
import subprocess
import sys


def repair(ring):
    """Drops the closing vertex, repeated consecutive vertices and zero-width spikes (a, b, a -> a),
    which the two-decimal rounding of the source leaves, until none remains; returns a closed ring."""
    pts = [tuple(p) for p in ring[:-1]]
    changed = True
    while changed:
        changed = False
        n = len(pts)
        for i in range(n):
            if pts[i] == pts[(i + 1) % n]:
                del pts[i]
                changed = True
                break
            if pts[(i - 1) % n] == pts[(i + 1) % n]:
                # Remove the tip and one copy of the repeated base vertex.
                for j in sorted({i, (i + 1) % n}, reverse=True):
                    del pts[j]
                changed = True
                break
    return pts + [pts[0]]


def write(out, code, ring):
    text = ",".join(f"[{x},{y}]" for x, y in ring)
    with open(out, "w", encoding="utf-8") as f:
        f.write('{"type":"Feature","properties":{"A3":"%s","note":"largest outer ring, holes and spikes dropped"},'
                '"geometry":{"type":"Polygon","coordinates":[[%s]]}}\n' % (code, text))


def main(argv):
    if len(argv) not in (4, 5):
        sys.stderr.write(__doc__)
        return 2
    source, code, out = argv[1], argv[2], argv[3]
    with open(source, encoding="utf-8") as f:
        data = json.load(f, parse_float=str, parse_int=str)
    for feature in data["features"]:
        if feature["properties"].get("A3") != code:
            continue
        geometry = feature["geometry"]
        polygons = geometry["coordinates"] if geometry["type"] == "MultiPolygon" else [geometry["coordinates"]]
        ring = repair(max((p[0] for p in polygons), key=len))
        while True:
            write(out, code, ring)
            if len(argv) < 5:
                break
            check = subprocess.run([argv[4], "decompose", out, "--method", "angle-bisector", "-o", "/dev/null"],
                                   capture_output=True, text=True)
            found = re.search(r"ring 0, vertex (\d+):", check.stderr)
            if check.returncode == 0 or not found:
                break
            print(f"{code}: dropping vertex {found.group(1)}: {check.stderr.strip()}", file=sys.stderr)
            vertices = ring[:-1]
            del vertices[int(found.group(1))]
            ring = repair(vertices + [vertices[0]])
        print(f"{code}: {len(ring) - 1} vertices -> {out}", file=sys.stderr)
        return 0
    print(f"extract_country.py: no feature with A3 = {code}", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
