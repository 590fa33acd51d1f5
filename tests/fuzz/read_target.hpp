// SPDX-License-Identifier: Apache-2.0
// The oracle of the reader targets: parse, map onto the grid (or the rational path), write back, reread.
#pragma once

#include <string_view>

#include "fuzz_support.hpp"
#include "msum/io.hpp"

namespace msum::fuzz {

/// Most bytes a reader target reads: enough for every construct of the formats, few enough that
/// the exact rational path stays fast on any input.
inline constexpr std::size_t kMaxTextBytes = 2048;

/// Parses `data` as `format`; a typed error is a fine answer. What parses and maps must write
/// as .dat, read back and map to the same polygons (canonical form on both sides), and every
/// writer must take it. A point or a segment reads as one or two points and no polygons (and
/// does not map: only a sum takes it).
inline int read_target(const std::uint8_t* data, std::size_t size, std::string_view format) {
  if (size > kMaxTextBytes) return 0;
  return guarded([&] {
    std::string_view text(reinterpret_cast<const char*>(data), size);
    Result<ParsedInput> parsed = parse_polygon_text(text, format, "fuzz");
    if (!parsed) return;
    // An operand without interior: one point or a segment's two ends, and no polygons.
    const std::size_t points = parsed.value().points.size();
    MSUM_FUZZ_CHECK(points <= 2 && (points == 0 || parsed.value().polygons.empty()), "a point or segment read with polygons");
    Result<InputMapping> mapping = map_inputs({&parsed.value()}, {});
    if (!mapping) return;
    RatPolygonSet polygons = input_polygons(mapping.value(), 0);
    std::string dat = write_dat(polygons);
    (void)write_wkt(polygons);
    (void)write_geojson(polygons);
    (void)write_json(polygons);
    Result<ParsedInput> again = parse_polygon_text(dat, ".dat", "fuzz-again");
    if (!again) fail("write_dat output does not read back: " + again.error().describe() + "\n" + dat);
    Result<InputMapping> mapped_again = map_inputs({&again.value()}, {});
    if (!mapped_again) fail("write_dat output does not map back: " + mapped_again.error().describe() + "\n" + dat);
    RatPolygonSet back = input_polygons(mapped_again.value(), 0);
    canonicalize(polygons);
    canonicalize(back);
    MSUM_FUZZ_CHECK(polygons == back, "write_dat then read_dat changed the polygons:\n" + dat);
  });
}

}  // namespace msum::fuzz
