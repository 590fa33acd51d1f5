// SPDX-License-Identifier: Apache-2.0
// parse_format: output format names as the CLI takes them.
#include "msum/io.hpp"

namespace msum {

Result<Format> parse_format(std::string_view name) {
  if (name == "dat") return Format::Dat;
  if (name == "wkt") return Format::Wkt;
  if (name == "geojson") return Format::GeoJson;
  if (name == "json") return Format::Json;
  if (name == "svg") return Format::Svg;
  Error e;
  e.code = ErrorCode::Unsupported;
  e.message = "unknown output format '" + std::string(name) + "' (expected dat, wkt, geojson, json or svg)";
  return e;
}

}  // namespace msum
