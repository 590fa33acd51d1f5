// SPDX-License-Identifier: Apache-2.0
// `msum nfp INSTANCE.json`: the exact no-fit polygons of every ordered pair of oriented items of a
// nesting instance, and their inner-fit polygons in the strip, as JSON lines.
#include <iostream>
#include <memory>

#include "app_inputs.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "limits.hpp"
#include "method_options.hpp"
#include "msum/io.hpp"
#include "msum/nesting.hpp"
#include "output.hpp"
#include "stopwatch.hpp"

namespace msum::cli {

namespace {

struct NfpArgs {
  LimitOptions limits;
  std::string instance, output, strip_length;
  MethodOptions method;
  unsigned threads = 0;
  double tolerance = 1e-6;
  bool summary = false;
  CLI::Option* summary_option = nullptr;
};

int run_nfp(const NfpArgs& args) {
  auto sum = to_sum_options(args.method);
  if (!sum) return report(sum.error());
  if (auto e = check_rotation_tolerance(args.tolerance, "--tolerance")) return report(*e);
  auto instance = [&] {
    const Stage reading("reading " + args.instance);
    return parse_nesting_file(args.instance);
  }();
  if (!instance) return report(instance.error());
  NfpOptions options;
  options.threads = args.threads;
  options.tolerance_degrees = args.tolerance;
  options.sum = sum.value();
  if (!args.strip_length.empty()) {
    auto length = parse_strip_length(args.strip_length, "--strip-length");
    if (!length) return report(length.error());
    options.strip_length = length.value();
  }
  const std::optional<Limits> worker_limits = limits_for_workers();
  if (worker_limits) options.limits = &*worker_limits;
  Stage summing("summing no-fit polygons", "sum");
  options.progress = [&summing](std::size_t done, std::size_t total) { summing.at(done, total); };
  Stopwatch clock;
  auto set = no_fit_polygons(instance.value(), options);
  if (!set) return report(set.error());
  const double ms = clock.milliseconds();
  const NfpSet& s = set.value();
  {
    const Stage writing("writing the output");
    if (int rc = write_output(args.output, write_nfp_lines(s, instance.value(), args.tolerance)); rc != kExitOk) return rc;
  }
  const bool summary = args.summary_option->count() > 0 ? args.summary : !args.output.empty();
  if (summary) {
    std::cerr << "msum nfp " << args.instance << '\n'
              << "  " << s.oriented.size() << " oriented items, " << s.nfps.size() << " no-fit polygons (" << s.sums
              << " sums, " << s.from_cache << " from the cache or mirrored), " << s.ifps.size() << " inner-fit polygons; "
              << ms << " ms\n";
  }
  return kExitOk;
}

}  // namespace

Command add_nfp_command(CLI::App& app) {
  auto args = std::make_shared<NfpArgs>();
  CLI::App* cmd = app.add_subcommand("nfp", "No-fit and inner-fit polygons of a nesting instance (ESICUP JSON), exactly");
  cmd->footer(
      "One JSON line per ordered pair of (item, orientation): the NFP A + -(B - b0) with b0 B's first\n"
      "vertex, and its perfect fits as the tight set; then one line per (item, orientation) with its\n"
      "inner-fit polygon in the strip [0, length] x [0, strip_height]. A header line first records the\n"
      "rotations: multiples of 90 degrees are exact, other angles rational within --tolerance.\n"
      "Identical bytes for any --threads. Example: msum nfp shirts.json --threads 2 -o shirts.nfp.jsonl");
  cmd->add_option("INSTANCE", args->instance, "ESICUP strip-packing instance (JSON)")->required()->type_name("FILE");
  cmd->add_option("--threads", args->threads, "Worker threads (0: one per core) [default: 0]")->check(CLI::Range(0u, 1024u));
  cmd->add_option("--tolerance", args->tolerance, "Largest rotation error allowed for angles that are not multiples of 90, in degrees")
      ->capture_default_str();
  cmd->add_option("--strip-length", args->strip_length,
                  "Strip length for the inner-fit polygons [default: the sum of demand x widest width]")
      ->type_name("L");
  cmd->add_option("-o,--output", args->output, "Write the lines to FILE instead of stdout")->type_name("FILE");
  args->summary_option = cmd->add_flag("--summary,!--no-summary", args->summary,
                                       "Print a human summary on stderr [default: only with -o]");
  add_method_options(*cmd, args->method);
  add_limit_options(*cmd, args->limits);
  return {cmd, [args] { return run_with_limits(args->limits, [&] { return run_nfp(*args); }); }};
}

}  // namespace msum::cli
