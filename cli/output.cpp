// SPDX-License-Identifier: Apache-2.0
// Output format choice (flag, then file extension) and writing to a file or stdout.
#include "output.hpp"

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
    auto by_extension = parse_format(std::string_view(path).substr(dot + 1));
    if (by_extension) return by_extension;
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
