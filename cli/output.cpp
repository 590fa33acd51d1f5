// SPDX-License-Identifier: Apache-2.0
// Output format choice (flag, then file extension) and writing to a file or stdout.
#include "output.hpp"

#include <cctype>
#include <cstring>
#include <fstream>
#include <iostream>

#include "exit_codes.hpp"

namespace msum::cli {

Result<Format> choose_format(const std::string& name, const std::string& path, Format fallback) {
  if (!name.empty()) return parse_format(name);
  auto dot = path.rfind('.');
  auto slash = path.rfind('/');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) {
    std::string extension = path.substr(dot + 1);
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    auto by_extension = parse_format(extension);
    if (by_extension) return by_extension;
    // Writing dat into "sum.txt" or "sum.png" would be a surprise: say so instead.
    Error e;
    e.code = ErrorCode::Unsupported;
    e.message = "cannot tell the output format from the extension of '" + path + "' (." + path.substr(dot + 1) +
                " is none of .dat, .wkt, .geojson, .json, .svg); give --format";
    return e;
  }
  return fallback;
}

int write_output(const std::string& path, const std::string& text) {
  if (path.empty()) {
    std::cout << text << std::flush;
    return std::cout ? kExitOk : report(kExitUsage, "cannot write to standard output");
  }
  std::ofstream out(path, std::ios::binary);
  if (out) out << text;
  if (out) out.close();
  if (!out) return report(kExitUsage, "cannot write " + path + ": " + std::strerror(errno));
  return kExitOk;
}

}  // namespace msum::cli
