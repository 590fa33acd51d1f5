// SPDX-License-Identifier: Apache-2.0
// Names of the polygon module's public enum (Location).
#include "kernel/name_table.hpp"
#include "msum/polygon.hpp"

namespace msum {

namespace {
constexpr detail::NameTable<Location, 3> kLocations{{{
    {Location::Outside, "outside"},
    {Location::Boundary, "boundary"},
    {Location::Inside, "inside"},
}}};
}  // namespace

std::string_view to_string(Location location) { return kLocations.name(location); }
std::optional<Location> parse_location(std::string_view name) { return kLocations.parse(name); }

}  // namespace msum
