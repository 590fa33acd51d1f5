# SPDX-License-Identifier: Apache-2.0
# Reads and writes the simple polygons of CGAL .dat files exactly (Fractions), for perimeters and rotated copies.
from fractions import Fraction
import math


def read_dat(path):
    """The first polygon's outer ring of a .dat file, as exact (x, y) Fractions."""
    with open(path, encoding="utf-8") as f:
        tokens = f.read().split()
    n = int(tokens[0])
    return [(Fraction(tokens[1 + 2 * i]), Fraction(tokens[2 + 2 * i])) for i in range(n)]


def write_dat(path, ring):
    with open(path, "w", encoding="utf-8") as f:
        f.write(f"{len(ring)}\n")
        for x, y in ring:
            f.write(f"{x} {y}\n")


def rotated(ring):
    """The ring turned by 90 degrees counter-clockwise about the origin: (x, y) -> (-y, x)."""
    return [(-y, x) for x, y in ring]


def perimeter(ring):
    n = len(ring)
    return sum(math.dist(tuple(map(float, ring[i])), tuple(map(float, ring[(i + 1) % n]))) for i in range(n))
