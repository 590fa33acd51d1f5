// SPDX-License-Identifier: Apache-2.0
// Choosing the output format and writing the output to a file or stdout.
#pragma once

#include <cstddef>
#include <string>

#include "msum/io.hpp"

namespace msum::cli {

/// The format named by --format; else the one the -o file's extension names (.dat, .wkt,
/// .geojson, .json, .svg, in any case); else, when the file has no extension or there is no -o,
/// `fallback`. An unknown name or extension is ErrorCode::Unsupported (exit 2).
Result<Format> choose_format(const std::string& name, const std::string& path, Format fallback);

/// Writes `text` to `path`, or to stdout when `path` is empty. Returns kExitOk, or prints
/// "cannot write PATH" and returns kExitUsage.
int write_output(const std::string& path, const std::string& text);

/// "1 segment", "3 segments": a count with its noun for the human summaries.
inline std::string counted(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace msum::cli
