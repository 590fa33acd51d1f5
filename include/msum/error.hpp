// SPDX-License-Identifier: Apache-2.0
// Typed errors for invalid input and internal failures, and the Result<T> that carries them.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <version>
#if defined(__cpp_lib_source_location)
#include <source_location>
#endif

namespace msum {

#if defined(__cpp_lib_source_location)
using SourceLocation = std::source_location;
#else
/// Where an InternalError was raised, for compilers whose standard library lacks
/// std::source_location: clang 14 with libstdc++ 12 (Debian 12's clang, which builds the fuzz
/// targets) has no __builtin_source_location, but has the three builtins used here.
struct SourceLocation {
  static constexpr SourceLocation current(const char* file = __builtin_FILE(), unsigned line = __builtin_LINE(),
                                          const char* function = __builtin_FUNCTION()) noexcept {
    SourceLocation where;
    where.file_ = file;
    where.line_ = line;
    where.function_ = function;
    return where;
  }
  constexpr const char* file_name() const noexcept { return file_; }
  constexpr unsigned line() const noexcept { return line_; }
  constexpr const char* function_name() const noexcept { return function_; }

 private:
  const char* file_ = "";
  unsigned line_ = 0;
  const char* function_ = "";
};
#endif

/// What is wrong with an input. The CLI maps each code to an exit status (DESIGN.md):
/// Syntax..HoleCrossing -> 3 (invalid input), OutOfRange and Inexact -> 4 (outside the exact range),
/// Unsupported -> 2 (usage), ResourceLimit -> 5 (a limit the caller set was reached), Io -> 66 (an
/// input file cannot be opened or read), Blocked -> 3 (a placement the input asks for is not free).
enum class ErrorCode {
  Syntax,             ///< non-numeric token, truncated file, malformed WKT/GeoJSON
  EmptyRing,          ///< a ring with no vertices (CGAL writes an unbounded polygon this way)
  TooFewVertices,     ///< fewer than three distinct vertices
  RepeatedVertex,     ///< the same vertex twice in a ring (not consecutively: that is ZeroLengthEdge)
  ZeroLengthEdge,     ///< two consecutive equal vertices
  ZeroArea,           ///< the ring encloses no area (all vertices collinear)
  SelfIntersection,   ///< two edges of one ring cross or overlap
  HoleOutside,        ///< a hole is not inside its outer ring
  HoleCrossing,       ///< a hole crosses or overlaps the outer ring or another hole
  OutOfRange,         ///< a coordinate outside the exact range (kernel.hpp, kMaxAbsCoord)
  Inexact,            ///< a decimal/rational coordinate that no admissible scale maps onto the grid
  Unsupported,        ///< a valid input that the chosen method does not accept (e.g. holes for greedy-convex)
  Io,                 ///< an input file that cannot be opened or read (missing, a directory, no permission)
  ResourceLimit,      ///< a time or memory limit of the caller's Budget was reached (budget.hpp, LimitExceeded)
  Blocked,            ///< a placement the input asks for overlaps an obstacle (a plan's start or goal)
};

/// The code's name as in messages and JSON: "syntax", "empty-ring", ..., "unsupported".
std::string_view to_string(ErrorCode code);
std::optional<ErrorCode> parse_error_code(std::string_view name);

/// An input defect with the place it was found. Indices are 0-based; -1 means "not applicable".
struct Error {
  ErrorCode code = ErrorCode::Syntax;
  std::string message;  ///< complete sentence, e.g. "edge 3-4 crosses edge 7-8"
  std::string file;     ///< set by readers
  int polygon = -1;     ///< which polygon with holes of a set (or feature)
  int ring = -1;        ///< 0 = outer ring, 1.. = holes
  int vertex = -1;

  /// "a.dat: polygon 0, ring 1, vertex 4: edge 3-4 crosses edge 7-8"
  std::string describe() const;
};

/// Thrown by MSUM_CHECK: always a bug in msum, never a user error (exit status 70).
class InternalError : public std::logic_error {
 public:
  explicit InternalError(const std::string& what,
                         SourceLocation where = SourceLocation::current());
};

/// Thrown where a Result cannot be returned (deep inside a pipeline) to carry an input Error out.
class InputError : public std::runtime_error {
 public:
  explicit InputError(Error error) : std::runtime_error(error.describe()), error_(std::move(error)) {}
  const Error& error() const { return error_; }

 private:
  Error error_;
};

/// The subset of std::expected that msum uses.
template <class T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}        // NOLINT(google-explicit-constructor)
  Result(Error error) : v_(std::move(error)) {}    // NOLINT(google-explicit-constructor)
  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  const Error& error() const { return std::get<1>(v_); }
  /// The value, or throw InputError.
  T take() && {
    if (!ok()) throw InputError(error());
    return std::get<0>(std::move(v_));
  }

 private:
  std::variant<T, Error> v_;
};

}  // namespace msum

/// Always-on O(1) invariant check; failure throws msum::InternalError.
#define MSUM_CHECK(cond)                                                        \
  do {                                                                          \
    if (!(cond)) throw ::msum::InternalError("check failed: " #cond);           \
  } while (0)
