// SPDX-License-Identifier: Apache-2.0
// `msum bench A B`: times the sum (parsing excluded) and prints one JSON line of measurements.
#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <type_traits>

#include "msum/boolean.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "heap_accounting.hpp"
#include "inputs.hpp"
#include "limits.hpp"
#include "method_options.hpp"
#include "stopwatch.hpp"

namespace msum::cli {

namespace {

struct BenchArgs {
  LimitOptions limits;
  std::string a, b;
  MethodOptions method;
  InputOptions input;
  int repeat = 5;
  std::string op;  ///< a Boolean operation to time instead of the sum
  bool tight = false;  ///< --tight: time the sum with its tight set
  bool heap = false;   ///< --heap: report the computation's peak heap
};

// The peak heap of the computations run through it (--heap), beyond what was live before each.
class HeapPeak {
 public:
  explicit HeapPeak(bool on) : on_(on) {
    if (on_) enable_heap_accounting();
  }
  template <class F>
  auto run(F&& f) {
    std::optional<HeapBaseline> base;
    if (on_) base.emplace();
    auto result = f();
    if (on_) bytes_ = std::max(bytes_, thread_heap_peak());
    return result;
  }
  void report(nlohmann::ordered_json& j) const {
    if (on_) j["heap_peak_bytes"] = bytes_;
  }

 private:
  bool on_;
  std::size_t bytes_ = 0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// "scale": the exponent k of the io grid (null on the rational path), "translated": whether an
// offset was needed to keep the inputs in range.
void scale_fields(nlohmann::ordered_json& j, const Inputs& in) {
  if (in.mapping.path == SumPath::Grid) {
    j["scale"] = in.mapping.grid.scale_exponent;
  } else {
    j["scale"] = nullptr;
  }
  j["translated"] = in.mapping.translated();
}

nlohmann::ordered_json measurements(const BenchArgs& args, const SumOptions& o, const Inputs& in,
                                    const std::vector<double>& ms, const SumResult& r) {
  const SumStats& s = r.stats;
  const std::vector<RatPolygonWithHoles>& sum = r.polygons;
  nlohmann::ordered_json j;
  j["inputs"] = {args.a, args.b};
  j["method"] = to_string(o.method);
  // What ran (auto's choice); the convolutions decompose nothing and take no union of convex
  // sums: null there.
  const bool pieces = s.method_run == SumMethod::Decomposition;
  j["decomposition_p"] = pieces ? nlohmann::ordered_json(msum::to_string(s.decomposition_p_run)) : nullptr;
  j["decomposition_q"] = pieces ? nlohmann::ordered_json(msum::to_string(s.decomposition_q_run)) : nullptr;
  j["union"] = pieces ? nlohmann::ordered_json(to_string(o.union_method)) : nullptr;
  j["repeat"] = ms.size();
  j["ms_median"] = median(ms);
  j["ms_min"] = *std::min_element(ms.begin(), ms.end());
  j["ms_max"] = *std::max_element(ms.begin(), ms.end());
  j["ms_read"] = in.ms_read;
  scale_fields(j, in);
  j["input_vertices_p"] = input_vertex_count(in.mapping, 0);
  j["input_vertices_q"] = input_vertex_count(in.mapping, 1);
  j["output_polygons"] = sum.size();
  j["area"] = to_exact_string(area(sum));
  j["tight"] = r.has_tight_set;
  j["tight_points"] = r.tight.points.size();
  j["tight_segments"] = r.tight.segments.size();
  // Every SumStats field, by the one list of them (sum.hpp, visit_stats).
  visit_stats(s, [&](const char* key, const auto& value) {
    if constexpr (std::is_arithmetic_v<std::decay_t<decltype(value)>>) {
      j[key] = value;
    } else {
      j[key] = std::string(value);
    }
  });
  return j;
}

// `--op NAME`: the same JSON line for a Boolean operation (sum-only fields left out).
int run_boolean_bench(const BenchArgs& args) {
  const std::optional<BooleanOp> op = parse_boolean_op(args.op);
  if (!op) return report(kExitUsage, "unknown --op '" + args.op + "' (union, intersection, difference, xor)");
  LoadOptions load;
  load.common_offset = true;
  auto inputs = load_inputs({args.a, args.b}, args.input, load);
  if (!inputs) return report(inputs.error());
  const Inputs& in = inputs.value();
  // The operation alone is timed: operands built before, the result mapped back after.
  const BooleanOperands operands = boolean_operands(in.mapping);
  std::vector<double> ms;
  std::optional<BooleanResult> last;
  HeapPeak heap(args.heap);
  Stage timing("timing", "run");
  for (int i = 0; i < args.repeat; ++i) {
    timing.at(static_cast<std::size_t>(i) + 1, static_cast<std::size_t>(args.repeat));
    Stopwatch clock;
    BooleanResult r = heap.run([&] { return boolean_operation(operands.a, operands.b, *op); });
    ms.push_back(clock.milliseconds());
    last = std::move(r);
  }
  last = boolean_in_input_units(std::move(*last), in.mapping);
  const RatPolygonSet& result = last->polygons;
  const BooleanStats& s = last->stats;
  nlohmann::ordered_json j;
  j["inputs"] = {args.a, args.b};
  j["method"] = "boolean";
  j["op"] = std::string(to_string(*op));
  j["repeat"] = ms.size();
  j["ms_median"] = median(ms);
  j["ms_min"] = *std::min_element(ms.begin(), ms.end());
  j["ms_max"] = *std::max_element(ms.begin(), ms.end());
  j["ms_read"] = in.ms_read;
  j["path"] = msum::to_string(in.mapping.path);
  scale_fields(j, in);
  j["input_vertices_p"] = input_vertex_count(in.mapping, 0);
  j["input_vertices_q"] = input_vertex_count(in.mapping, 1);
  j["pieces_p"] = 0;
  j["pieces_q"] = 0;
  j["input_segments"] = s.input_segments;
  j["arrangement_vertices"] = s.arrangement_vertices;
  j["arrangement_edges"] = s.arrangement_edges;
  j["arrangement_faces"] = s.arrangement_faces;
  j["output_polygons"] = result.size();
  j["output_vertices"] = s.output_vertices;
  j["holes"] = s.holes;
  j["degenerate_segments"] = last->degenerate.segments.size();
  j["degenerate_points"] = last->degenerate.points.size();
  j["area"] = to_exact_string(area(result));
  heap.report(j);
  std::cout << j.dump() << '\n';
  return kExitOk;
}

int run_bench(const BenchArgs& args) {
  if (!args.op.empty()) return run_boolean_bench(args);
  auto options = to_sum_options(args.method);
  if (!options) return report(options.error());
  auto inputs = load_inputs({args.a, args.b}, args.input);
  if (!inputs) return report(inputs.error());
  const Inputs& in = inputs.value();
  if (args.input.snap) report_snapping(in);

  SumOptions sum_options = options.value();
  sum_options.force_rational = force_rational(args.input);
  sum_options.tight_set = args.tight;
  std::vector<double> ms;
  std::optional<SumResult> last;
  HeapPeak heap(args.heap);
  Stage timing("timing", "run");
  for (int i = 0; i < args.repeat; ++i) {
    timing.at(static_cast<std::size_t>(i) + 1, static_cast<std::size_t>(args.repeat));
    Stopwatch clock;
    auto result = heap.run([&] { return sum_inputs(in.mapping, sum_options); });
    ms.push_back(clock.milliseconds());
    if (!result) return report(name_operand(result.error(), in));
    last = std::move(result).value();
  }
  nlohmann::ordered_json j = measurements(args, options.value(), in, ms, *last);
  heap.report(j);
  std::cout << j.dump() << '\n';
  return kExitOk;
}

}  // namespace

Command add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Time A + B and print one JSON line of measurements");
  cmd->footer(
      "ms_median and ms_min time the computation alone (parsing excluded, decomposition included);\n"
      "area is exact (p/q) in input units.\n"
      "Example: msum bench tests/data/cgal/bench/comb.dat:1 tests/data/cgal/bench/comb.dat:2 --repeat 9");
  cmd->add_option("A", args->a, "First polygon file (P)")->required()->type_name("FILE");
  cmd->add_option("B", args->b, "Second polygon file (Q)")->required()->type_name("FILE");
  add_method_options(*cmd, args->method);
  cmd->add_option("--repeat", args->repeat, "How many times to compute the sum")
      ->type_name("K")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_flag("--heap", args->heap,
                "Also report heap_peak_bytes: the most heap the computation held at once, beyond its inputs (counted by "
                "this binary's allocator, GMP's included; the largest over the repeats; the timings then include the counting)");
  cmd->add_flag("--tight", args->tight, "Time the sum with its tight set (ms_tight: the tight set's own part)");
  cmd->add_option("--op", args->op, "Time the Boolean operation NAME (union, intersection, difference, xor) instead of the sum")
      ->type_name("NAME");
  add_input_options(*cmd, args->input);
  add_limit_options(*cmd, args->limits);
  return {cmd, [args] { return run_with_limits(args->limits, [&] { return run_bench(*args); }); }};
}

}  // namespace msum::cli
