// SPDX-License-Identifier: Apache-2.0
// Output format names as the CLI takes them: to_string(Format) and parse_format.
#include "kernel/name_table.hpp"
#include "msum/io.hpp"

namespace msum {

namespace {
constexpr detail::NameTable<Format, 5> kFormats{{{
    {Format::Dat, "dat"},
    {Format::Wkt, "wkt"},
    {Format::GeoJson, "geojson"},
    {Format::Json, "json"},
    {Format::Svg, "svg"},
}}};
}  // namespace

std::string_view to_string(Format format) { return kFormats.name(format); }

Result<Format> parse_format(std::string_view name) {
  if (std::optional<Format> f = kFormats.parse(name)) return *f;
  Error e;
  e.code = ErrorCode::Unsupported;
  e.message = "unknown output format '" + std::string(name) + "' (expected dat, wkt, geojson, json or svg)";
  return e;
}

}  // namespace msum
