// SPDX-License-Identifier: Apache-2.0
// Resolves a feature selector (N or KEY=VALUE) to the index the GeoJSON reader takes.
#include "feature_select.hpp"

#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

namespace msum::cli {

namespace {

Error selector_error(const std::string& file, std::string message) {
  Error e;
  e.code = ErrorCode::Unsupported;
  e.file = file;
  e.message = std::move(message);
  return e;
}

bool ends_with_ci(std::string_view s, std::string_view suffix) {
  if (s.size() < suffix.size()) return false;
  return std::equal(suffix.begin(), suffix.end(), s.end() - static_cast<std::ptrdiff_t>(suffix.size()),
                    [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == b; });
}

// A property's value as the selector compares it: a string as itself, a number or boolean as JSON.
std::optional<std::string> property_text(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number() || v.is_boolean()) return v.dump();
  return std::nullopt;
}

}  // namespace

bool is_geojson_name(std::string_view name) { return ends_with_ci(name, ".geojson") || ends_with_ci(name, ".json"); }

bool is_index_selector(const std::string& selector) {
  return !selector.empty() && selector.size() <= 9 &&
         std::all_of(selector.begin(), selector.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

std::optional<Error> check_feature_selector(const std::string& selector) {
  if (is_index_selector(selector)) return std::nullopt;
  const std::size_t eq = selector.find('=');
  if (eq != std::string::npos && eq > 0) return std::nullopt;
  return selector_error("", "feature selector '" + selector + "' is neither an index N (0-based) nor KEY=VALUE");
}

Result<int> resolve_feature(std::string_view text, const std::string& file, const std::string& selector) {
  if (is_index_selector(selector)) return std::stoi(selector);
  if (auto e = check_feature_selector(selector)) return *e;
  const std::size_t eq = selector.find('=');
  const std::string key = selector.substr(0, eq), value = selector.substr(eq + 1);
  const nlohmann::json root = nlohmann::json::parse(text, nullptr, false);
  if (root.is_discarded() || !root.is_object() || root.value("type", std::string()) != "FeatureCollection" ||
      !root.contains("features") || !root["features"].is_array())
    return selector_error(file, "feature " + selector + " was asked for, but the file is not a GeoJSON FeatureCollection");
  const nlohmann::json& features = root["features"];
  std::vector<int> matches;
  for (std::size_t k = 0; k < features.size(); ++k) {
    const nlohmann::json& f = features[k];
    if (!f.is_object() || !f.contains("properties") || !f["properties"].is_object()) continue;
    const nlohmann::json& properties = f["properties"];
    auto it = properties.find(key);
    if (it == properties.end()) continue;
    if (property_text(*it) == value) matches.push_back(static_cast<int>(k));
  }
  if (matches.size() == 1) return matches[0];
  const std::string count = std::to_string(features.size()) + (features.size() == 1 ? " feature" : " features");
  if (matches.empty()) return selector_error(file, "no feature has " + selector + " (the collection has " + count + ")");
  return selector_error(file, "features " + std::to_string(matches[0]) + " and " + std::to_string(matches[1]) +
                                  " both have " + selector + "; select one by index");
}

}  // namespace msum::cli
