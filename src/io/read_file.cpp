// SPDX-License-Identifier: Apache-2.0
// parse_polygon_file / parse_polygon_text: the format from the extension, a ":K" selector, dispatch.
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/read_internal.hpp"
#include "kernel/budget_tick.hpp"

namespace msum {

namespace {

std::string lower_extension(std::string_view name) {
  std::size_t slash = name.find_last_of('/');
  std::size_t dot = name.find_last_of('.');
  if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)) return {};
  std::string ext(name.substr(dot));
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

Result<ParsedInput> dispatch(std::string_view text, std::string_view format_hint, const std::string& file,
                             int selector, const ParseOptions& options) {
  std::string ext = lower_extension(format_hint);
  if (ext.empty() && !format_hint.empty() && format_hint[0] != '.') ext = lower_extension("." + std::string(format_hint));
  if (selector > 0 && ext != ".dat") {
    return detail::read_error(file, "a ':K' selector is only for .dat files holding polygons back to back", -1, -1, -1,
                              ErrorCode::Unsupported);
  }
  if (ext == ".dat") return detail::read_dat(text, file, selector);
  if (ext == ".wkt") return detail::read_wkt(text, file);
  if (ext == ".geojson" || ext == ".json") return detail::read_geojson(text, file, options);
  return detail::read_error(file, "unknown input format '" + std::string(format_hint) +
                                      "' (expected .dat, .wkt, .geojson or .json)",
                            -1, -1, -1, ErrorCode::Unsupported);
}

std::string lower_first(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[0])));
  return s;
}

}  // namespace

Result<std::string> detail::read_whole_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return detail::read_error(path, "cannot open the file: it is a directory", -1, -1, -1, ErrorCode::Io);
  }
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::string why = errno != 0 ? lower_first(std::strerror(errno)) : "unknown reason";
    return detail::read_error(path, "cannot open the file: " + why, -1, -1, -1, ErrorCode::Io);
  }
  // istream::read, unlike `<< rdbuf()`, sets badbit on the input stream when the read fails.
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    detail::budget_tick();
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) {
    std::string why = errno != 0 ? lower_first(std::strerror(errno)) : "read error";
    return detail::read_error(path, "cannot read the file: " + why, -1, -1, -1, ErrorCode::Io);
  }
  return text;
}

Result<ParsedInput> parse_polygon_file(const std::string& spec, const ParseOptions& options) {
  std::string path = spec;
  int selector = 0;
  // "FILE:K": a trailing colon and 1-3 digits select the K-th polygon of a back-to-back file.
  if (std::size_t colon = spec.find_last_of(':'); colon != std::string::npos && colon + 1 < spec.size() &&
                                                  spec.size() - colon - 1 <= 3) {
    bool digits = true;
    for (std::size_t i = colon + 1; i < spec.size(); ++i) digits = digits && std::isdigit(static_cast<unsigned char>(spec[i]));
    if (digits) {
      path = spec.substr(0, colon);
      selector = std::stoi(spec.substr(colon + 1));
      if (selector < 1) {
        return detail::read_error(path, "selector :" + spec.substr(colon + 1) + " must be 1 or more (1 = first polygon)",
                                  -1, -1, -1, ErrorCode::Unsupported);
      }
    }
  }
  auto text = detail::read_whole_file(path);
  if (!text) return text.error();
  // Messages name the polygon as given, selector included ("chain.dat:2").
  return dispatch(text.value(), path, selector > 0 ? spec : path, selector, options);
}

Result<ParsedInput> parse_polygon_text(std::string_view text, std::string_view format_hint,
                                       const std::string& file_name, const ParseOptions& options) {
  return dispatch(text, format_hint, file_name, 0, options);
}

}  // namespace msum
