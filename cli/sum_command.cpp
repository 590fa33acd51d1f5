// SPDX-License-Identifier: Apache-2.0
// `msum sum A B`: the Minkowski sum of two polygon files, written in a chosen format.
#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "inputs.hpp"
#include "limits.hpp"
#include "method_options.hpp"
#include "operations.hpp"
#include "output.hpp"
#include "stopwatch.hpp"
#include "summary.hpp"

namespace msum::cli {

namespace {

struct SumArgs {
  LimitOptions limits;
  std::string a, b;
  MethodOptions method;
  InputOptions input;
  std::string format, output, svg;
  bool summary = false;
  bool tight = false;
  bool exact_area = false;
  CLI::Option* summary_option = nullptr;
  CLI::Option* tight_option = nullptr;  ///< --tight / --no-tight given (default: on for json)
};

// Results of sum_inputs are in input units already.
SvgScene make_scene(const Inputs& in, const SumResult& r, const std::vector<RatPolygonWithHoles>& sum) {
  SvgScene scene;
  scene.p = operand_polygons(in, 0);  // a point or a segment as a ring of one or two vertices
  scene.q = operand_polygons(in, 1);
  scene.pieces_p = r.pieces_p;
  scene.pieces_q = r.pieces_q;
  scene.sum = sum;
  scene.arrangement_edges = r.arrangement_edges;
  if (r.has_tight_set) scene.tight = r.tight;
  return scene;
}

std::string render(Format format, const std::vector<RatPolygonWithHoles>& sum, const SumResult& r,
                   const Inputs& in) {
  // The tight set goes into every format but dat, which holds polygons only (DESIGN.md).
  const TightSet* t = r.has_tight_set ? &r.tight : nullptr;
  switch (format) {
    case Format::Dat: return write_dat(sum);
    case Format::Wkt: return write_wkt(sum, t);
    case Format::GeoJson: return write_geojson(sum, t);
    case Format::Json: return sum_json(r);
    case Format::Svg: return write_svg(make_scene(in, r, sum));
  }
  return {};
}

int run_sum(const SumArgs& args) {
  auto options = to_sum_options(args.method);
  if (!options) return report(options.error());
  auto format = choose_format(args.format, args.output, Format::Dat);
  if (!format) return report(format.error());
  LoadOptions load;
  load.allow_point_or_segment = true;
  auto inputs = load_inputs({args.a, args.b}, args.input, load);
  if (!inputs) return report(inputs.error());
  const Inputs& in = inputs.value();
  if (args.input.snap && !in.point_or_segment) report_snapping(in);

  SumOptions sum_options = options.value();
  sum_options.keep_details = format.value() == Format::Svg || !args.svg.empty();
  // The tight set is part of the exact JSON answer unless --no-tight; other formats on --tight.
  sum_options.tight_set = args.tight_option->count() > 0 ? args.tight : format.value() == Format::Json;
  sum_options.force_rational = force_rational(args.input);
  Stopwatch sum_clock;
  auto result = compute_sum(in, sum_options);
  double ms_sum = sum_clock.milliseconds();
  if (!result) return report(result.error());
  const SumResult& r = result.value();

  if (r.has_tight_set && format.value() == Format::Dat) {
    std::cerr << "msum: note: dat holds polygons only, so the tight set is not written; "
                 "--format json, wkt, geojson or svg include it\n";
  }
  Stopwatch write_clock;
  const Stage writing("writing the output");
  const std::vector<RatPolygonWithHoles>& sum = r.polygons;
  if (int rc = write_output(args.output, render(format.value(), sum, r, in)); rc != kExitOk) return rc;
  if (!args.svg.empty())
    if (int rc = write_output(args.svg, write_svg(make_scene(in, r, sum))); rc != kExitOk) return rc;
  double ms_write = write_clock.milliseconds();

  bool summary = args.summary_option->count() > 0 ? args.summary : !args.output.empty();
  if (summary) {
    std::cerr << "msum sum " << args.a << " " << args.b << '\n';
    SumSummary summary{{args.a, args.b}, &in, &sum_options, &r.stats, &sum, nullptr, in.ms_read, ms_sum, ms_write};
    if (r.has_tight_set) summary.tight = &r.tight;
    summary.exact_area = args.exact_area;
    print_summary(std::cerr, summary);
  }
  return kExitOk;
}

}  // namespace

Command add_sum_command(CLI::App& app) {
  auto args = std::make_shared<SumArgs>();
  CLI::App* cmd = app.add_subcommand("sum", "Minkowski sum A + B of two polygon files");
  cmd->footer(
      "Input files: .dat (CGAL text format), .wkt, .geojson/.json; FILE:1 / FILE:2 select a polygon of a\n"
      "two-polygon .dat file. Both inputs are put on one common grid (scaled, and translated where that\n"
      "keeps them in range), else summed on the exact rational path; output is in the units of the files.\n"
      "One input may be a point or a segment (WKT POINT or a two-point LINESTRING, GeoJSON Point or\n"
      "LineString): a point robot or a rod, summed exactly with the other input's polygons.\n"
      "Example: msum sum robot.dat room.dat --format svg -o sum.svg");
  cmd->add_option("A", args->a, "First polygon file (P)")->required()->type_name("FILE");
  cmd->add_option("B", args->b, "Second polygon file (Q)")->required()->type_name("FILE");
  add_method_options(*cmd, args->method);
  cmd->add_option("--format", args->format,
                  "Output format: dat (exact p/q), wkt, geojson (doubles, for viewing), json (exact, with "
                  "statistics), svg (picture) [default: from the -o extension, else dat]")
      ->check(CLI::IsMember({"dat", "wkt", "geojson", "json", "svg"}));
  cmd->add_option("-o,--output", args->output, "Write the result to FILE instead of stdout (and print the summary unless --no-summary)")
      ->type_name("FILE");
  cmd->add_option("--svg", args->svg, "Also write an SVG picture of inputs, pieces, sum and arrangement to FILE")
      ->type_name("FILE");
  args->tight_option = cmd->add_flag("--tight,!--no-tight", args->tight,
                "Also compute the tight set: placements where Q touches P without overlapping inside the sum "
                "(exact fits); written by every format but dat (json exactly; wkt, geojson and svg for viewing), "
                "counted in the summary [default: on for --format json, off otherwise]");
  args->summary_option = cmd->add_flag("--summary,!--no-summary", args->summary,
                                       "Print a human summary (sizes, exact area, stage times) on stderr "
                                       "[default: only with -o]");
  cmd->add_flag("--exact-area", args->exact_area,
                "In the summary, print the exact area p/q in full even when it has thousands of digits "
                "[default: the nearest double and the digit count when longer than " +
                    std::to_string(kMaxSummaryAreaChars) + " characters]");
  add_input_options(*cmd, args->input);
  add_limit_options(*cmd, args->limits);
  return {cmd, [args] { return run_with_limits(args->limits, [&] { return run_sum(*args); }); }};
}

}  // namespace msum::cli
