#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
# Writes the seed corpus of the binary fuzz targets (validate, decompose, sum, boolean) from small .dat files of tests/data.
"""Each polygon of a small .dat file is scaled into the signed-byte grid of fuzz_support.hpp
(rounded: a seed need not stay valid, the rejections are worth fuzzing too) and encoded as
decode_rings reads it. Run from the repository root: python3 tests/fuzz/make_seeds.py"""
import itertools
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]
DATA = ROOT / "tests/data"
CORPUS = ROOT / "tests/fuzz/corpus"
SOURCES = ["cgal/test/l_shape.dat", "cgal/test/pwh1.dat", "cgal/test/pwh2.dat", "cgal/test/pwh3.dat",
           "cgal/test/deg_square.dat", "cgal/test/small_robot.dat", "cgal/test/small_convex_robot.dat",
           "cgal/test/knife_part2.dat", "cgal/test/fork_part2.dat", "cgal/test/comb_part2.dat",
           "regress/diamond.dat", "bad/hole-sharing-edge.dat", "bad/t-junction.dat", "bad/spike.dat",
           "bad/self-intersection-bowtie.dat", "bad/hole-inside-hole.dat", "bad/repeated-vertex.dat"]


def number(token):
    if "/" in token:
        p, q = token.split("/")
        return float(p) / float(q)
    return float(token)


def read_dat(path):
    """The first polygon with holes of a .dat file, as rings of float pairs."""
    tokens = path.read_text().split()
    pos = 0

    def ring():
        nonlocal pos
        n = int(tokens[pos]); pos += 1
        pts = [(number(tokens[pos + 2 * i]), number(tokens[pos + 2 * i + 1])) for i in range(n)]
        pos += 2 * n
        return pts

    rings = [ring()]
    if pos < len(tokens):
        holes = int(tokens[pos]); pos += 1
        rings += [ring() for _ in range(holes)]
    return rings


def to_bytes_grid(rings, max_ring_vertices):
    """Rounds into [-100, 100] and drops vertices past the cap (the targets cap them too)."""
    m = max(abs(c) for r in rings for p in r for c in p) or 1
    f = 100.0 / m
    out = []
    for r in rings:
        out.append([(round(x * f), round(y * f)) for x, y in r[:max_ring_vertices]])
    return out


def encode_rings(rings, max_rings):
    b = bytearray([len(rings[:max_rings]) - 1])
    for r in rings[:max_rings]:
        b.append(len(r))
        for x, y in r:
            b += bytes([x & 0xFF, y & 0xFF])
    return bytes(b)


def polygons():
    for s in SOURCES:
        yield pathlib.Path(s).stem, read_dat(DATA / s)


def write(target, name, data):
    d = CORPUS / target
    d.mkdir(parents=True, exist_ok=True)
    (d / name).write_bytes(data)


def main():
    polys = [(n, to_bytes_grid(r, 10)) for n, r in polygons()]
    for n, r in polys:
        write("validate", n, bytes([2]) + encode_rings(r, 4))
        write("decompose", n, bytes([0, 1]) + encode_rings(r, 3))
    small = [(n, to_bytes_grid(r, 8)) for n, r in polygons() if n != "l_shape"][:8]
    for (n1, r1), (n2, r2) in itertools.islice(itertools.combinations(small, 2), 12):
        write("sum", f"{n1}+{n2}", bytes([0]) + encode_rings(r1, 2) + encode_rings(r2, 2))
        # Boolean: denominator 1, one member per set; the second shifted by a few units to overlap.
        shifted = [[(x + 7, y + 5) for x, y in ring] for ring in r2]
        write("boolean", f"{n1}+{n2}", bytes([0, 0]) + encode_rings(r1, 2) + bytes([0, 0]) + encode_rings(shifted, 2))


if __name__ == "__main__":
    main()
