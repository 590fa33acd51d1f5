// SPDX-License-Identifier: Apache-2.0
// Shared by the readers: exact number parsing, error construction, and the per-format entry points.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "msum/io.hpp"

namespace msum::detail {

/// The exact rational a number token spells, or why it is not one. Accepted: integers
/// ("-12"), rationals ("7/2", "-7/2"; the denominator is unsigned and non-zero), decimals with
/// an optional exponent ("0.03", ".5", "5.", "-1.5e3", "2E-2"). Never goes through a double.
/// Exponents are limited to |e| <= 1000 and tokens to kMaxNumberDigits digits: beyond either
/// bound a number "cannot be represented at all" (ErrorCode::OutOfRange, exit status 4).
struct ExactNumber {
  std::optional<mpq_class> value;
  std::string problem;  ///< set when !value: "not a number", "zero denominator", ...
  ErrorCode code = ErrorCode::Syntax;  ///< OutOfRange for a number beyond the bounds above
};
ExactNumber parse_exact_number(std::string_view token);

/// The token itself when short, else its first 24 characters and its length (error messages).
std::string token_excerpt(std::string_view token);

/// An ErrorCode::Syntax (or other code) error for `file`, located where known.
Error read_error(const std::string& file, std::string message, int polygon = -1, int ring = -1, int vertex = -1,
                 ErrorCode code = ErrorCode::Syntax);

/// The bytes of `path`, or an ErrorCode::Io error naming the file and the reason ("No such file or
/// directory", "is a directory", "Permission denied"). std::ifstream opens a directory without
/// complaint on Linux and then fails to read it, so that case is checked first.
Result<std::string> read_whole_file(const std::string& path);

/// `selector` is K of "FILE:K" (1-based), or 0 for none.
Result<ParsedInput> read_dat(std::string_view text, const std::string& file, int selector);
Result<ParsedInput> read_wkt(std::string_view text, const std::string& file);
Result<ParsedInput> read_geojson(std::string_view text, const std::string& file, const ParseOptions& options);

/// Drops the closing vertex of a WKT or GeoJSON ring, which must repeat the first; false when
/// the ring is not closed. Rings of fewer than two vertices are left alone (validation reports them).
bool drop_closing_vertex(RatRing& ring);

}  // namespace msum::detail
