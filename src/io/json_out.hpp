// SPDX-License-Identifier: Apache-2.0
// Pieces of the exact JSON writers shared by the sum, plan and other result writers.
#pragma once

#include <string>

#include "msum/polygon.hpp"
#include "msum/sum.hpp"

namespace msum::detail {

/// [["x","y"],...] with exact coordinates.
void append_ring(std::string& out, const RatRing& ring);
/// {"outer": ring, "holes": [ring, ...]}.
void append_polygon(std::string& out, const RatPolygonWithHoles& p);
/// ["x","y"].
void append_point(std::string& out, const RatPoint& p);
/// {"points": [...], "segments": [...]} on one line.
void append_tight_object(std::string& out, const TightSet& t);
/// `,\n  "tight": {"points": [...], "segments": [...]}`.
void append_tight(std::string& out, const TightSet& t);

}  // namespace msum::detail
