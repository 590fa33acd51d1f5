// SPDX-License-Identifier: Apache-2.0
// --feature SEL (and the API's "feature"): which feature of a GeoJSON FeatureCollection to read,
// by 0-based index or by a property, KEY=VALUE.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "msum/error.hpp"

namespace msum::cli {

/// True when `name` ends in .geojson or .json (any case): the inputs a feature selector applies to.
bool is_geojson_name(std::string_view name);

/// The index of the feature that `selector` names in the GeoJSON `text` of `file`:
/// - "N" (decimal digits): N itself (the reader refuses an N beyond the collection);
/// - "KEY=VALUE": the one feature whose properties have KEY equal to VALUE (a string property
///   compared as text, a number or boolean as its JSON text: "iso_n3=376"); none, or more than
///   one, is an error naming the file (ErrorCode::Unsupported, the CLI's exit status 2), and so
///   is a text that is not a FeatureCollection;
/// - anything else: an error saying what a selector looks like.
/// Only properties are read here; the geometry is left to the library's reader.
Result<int> resolve_feature(std::string_view text, const std::string& file, const std::string& selector);

/// An error when `selector` is neither "N" nor "KEY=VALUE" (checked even where no input is GeoJSON).
std::optional<Error> check_feature_selector(const std::string& selector);

/// True when `selector` is "N" (no text needed to resolve it).
bool is_index_selector(const std::string& selector);

}  // namespace msum::cli
