// SPDX-License-Identifier: Apache-2.0
// The options that choose the sum, union and decomposition methods (names: the library's tables).
#include "method_options.hpp"

#include <charconv>
#include <optional>
#include <utility>

#include "exit_codes.hpp"

namespace msum::cli {

namespace {

// Every name of an enum from the library's table: its enumerators are 0, 1, ... and to_string
// answers "?" past the last.
template <class E>
std::vector<std::string> names_of() {
  std::vector<std::string> names;
  for (int i = 0;; ++i) {
    const std::string_view name = msum::to_string(static_cast<E>(i));
    if (name == "?") return names;
    names.emplace_back(name);
  }
}

bool parse_coord(std::string_view text, Coord& value) {
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size() && !text.empty();
}

Result<DecompositionMethod> decomposition_or_default(const std::string& name, const std::string& fallback) {
  const std::string& chosen = name.empty() ? fallback : name;
  if (chosen.empty()) return DecompositionOptions{}.method;
  return parse_decomposition_method(chosen);
}

}  // namespace

std::string decomposition_names() {
  std::string names;
  for (DecompositionMethod m : all_decomposition_methods()) {
    if (!names.empty()) names += ", ";
    names += std::string(msum::to_string(m));
  }
  return names + ", " + std::string(msum::to_string(DecompositionMethod::None));
}

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::string sum_method_names() { return joined(names_of<SumMethod>()); }
std::string union_method_names() { return joined(names_of<UnionMethod>()); }

void add_method_options(CLI::App& command, MethodOptions& o) {
  command.add_option("--method", o.method,
                     "How to compute the sum (auto: chosen per pair; --decomposition* or --union with auto "
                     "mean decomposition)")
      ->check(CLI::IsMember(names_of<SumMethod>()))
      ->capture_default_str();
  auto* both = command.add_option("--decomposition", o.decomposition,
                                  "Convex decomposition of both inputs: " + decomposition_names() + " (default " +
                                      std::string(msum::to_string(DecompositionOptions{}.method)) + ")")
                   ->type_name("NAME");
  auto* p = command.add_option("--decomposition-p", o.decomposition_p, "Convex decomposition of A only")->type_name("NAME");
  auto* q = command.add_option("--decomposition-q", o.decomposition_q, "Convex decomposition of B only")->type_name("NAME");
  both->excludes(p)->excludes(q);
  command.add_option("--direction", o.direction, "Chord direction DX,DY for the slab decomposition (default 0,1)")
      ->type_name("DX,DY");
  command.add_option("--union", o.union_method,
                     "How to take the union of the convex sums (default " +
                         std::string(to_string(SumOptions{}.union_method)) + ")")
      ->check(CLI::IsMember(names_of<UnionMethod>()));
}

Result<Point> parse_direction(const std::string& text) {
  auto comma = text.find(',');
  Coord dx = 0, dy = 0;
  if (comma == std::string::npos || !parse_coord(std::string_view(text).substr(0, comma), dx) ||
      !parse_coord(std::string_view(text).substr(comma + 1), dy))
    return usage_error("--direction must be two integers DX,DY, e.g. 1,0 (got '" + text + "')");
  if (dx == 0 && dy == 0) return usage_error("--direction must not be 0,0");
  if (!in_exact_range(dx) || !in_exact_range(dy))
    return usage_error("--direction components must be within +-" + std::to_string(kMaxAbsCoord));
  return Point{dx, dy};
}

Result<SumOptions> to_sum_options(const MethodOptions& o) {
  SumOptions s;
  if (std::optional<SumMethod> m = parse_sum_method(o.method)) s.method = *m;
  // Asking for a decomposition or a union is asking for the decomposition method.
  const bool decomposition_asked = !o.decomposition.empty() || !o.decomposition_p.empty() ||
                                   !o.decomposition_q.empty() || !o.direction.empty() || !o.union_method.empty();
  if (s.method == SumMethod::Auto && decomposition_asked) s.method = SumMethod::Decomposition;
  if (std::optional<UnionMethod> u = parse_union_method(o.union_method)) s.union_method = *u;
  auto dp = decomposition_or_default(o.decomposition_p, o.decomposition);
  if (!dp) return dp.error();
  auto dq = decomposition_or_default(o.decomposition_q, o.decomposition);
  if (!dq) return dq.error();
  s.decomposition_p.method = dp.value();
  s.decomposition_q.method = dq.value();
  if (!o.direction.empty()) {
    auto d = parse_direction(o.direction);
    if (!d) return d.error();
    s.decomposition_p.direction = s.decomposition_q.direction = d.value();
  }
  return s;
}

}  // namespace msum::cli
