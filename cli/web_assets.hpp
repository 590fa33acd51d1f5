// SPDX-License-Identifier: Apache-2.0
// The page of msum serve and its bundled examples, compiled into the binary (cli/embed_assets.cmake).
#pragma once

#include <string_view>
#include <vector>

namespace msum::cli {

struct WebAsset {
  std::string_view name;  ///< "index.html", "app.js", "examples/knife.dat"
  std::string_view mime;  ///< Content-Type
  std::string_view body;
};

/// Every embedded file, in the order the build listed them.
const std::vector<WebAsset>& web_assets();

}  // namespace msum::cli
