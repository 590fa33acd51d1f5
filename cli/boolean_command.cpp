// SPDX-License-Identifier: Apache-2.0
// `msum boolean A B --op NAME`: union, intersection, difference or xor of two polygon files.
#include <iostream>
#include <memory>

#include "msum/boolean.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "inputs.hpp"
#include "limits.hpp"
#include "operations.hpp"
#include "output.hpp"
#include "stopwatch.hpp"

namespace msum::cli {

namespace {

struct BooleanArgs {
  LimitOptions limits;
  std::string a, b, op = "union";
  InputOptions input;
  std::string format, output;
  bool summary = false;
  CLI::Option* summary_option = nullptr;
};

std::string render(Format format, const BooleanResult& r, const Inputs& in) {
  const RatPolygonSet& polygons = r.polygons;
  switch (format) {
    case Format::Dat: return write_dat(polygons);
    case Format::Wkt: return write_wkt(polygons);
    case Format::GeoJson: return write_geojson(polygons);
    case Format::Json: return boolean_json(r);
    case Format::Svg: {
      SvgScene scene;
      scene.p = input_polygons(in.mapping, 0);
      scene.q = input_polygons(in.mapping, 1);
      scene.sum = polygons;
      return write_svg(scene);
    }
  }
  return {};
}

int run_boolean(const BooleanArgs& args) {
  const std::optional<BooleanOp> op = parse_boolean_op(args.op);
  if (!op) return report(kExitUsage, "unknown --op '" + args.op + "' (union, intersection, difference, xor)");
  auto format = choose_format(args.format, args.output, Format::Dat);
  if (!format) return report(format.error());
  // Both inputs take one offset: op(A + t, B + t) = op(A, B) + t.
  LoadOptions load;
  load.common_offset = true;
  auto inputs = load_inputs({args.a, args.b}, args.input, load);
  if (!inputs) return report(inputs.error());
  const Inputs& in = inputs.value();
  if (args.input.snap) report_snapping(in);

  Stopwatch clock;
  const BooleanResult r = boolean_inputs(in.mapping, *op);
  const double ms = clock.milliseconds();
  const RatPolygonSet& polygons = r.polygons;
  const PointsAndSegments& degenerate = r.degenerate;
  const Stage writing("writing the output");
  if (int rc = write_output(args.output, render(format.value(), r, in)); rc != kExitOk) return rc;

  const bool summary = args.summary_option->count() > 0 ? args.summary : !args.output.empty();
  if (summary) {
    std::cerr << "msum boolean " << args.a << " " << args.b << " --op " << to_string(*op) << '\n'
              << "  result: " << polygons.size() << (polygons.size() == 1 ? " polygon, " : " polygons, ")
              << r.stats.output_vertices << " vertices, " << r.stats.holes << (r.stats.holes == 1 ? " hole" : " holes")
              << "; degenerate parts: " << counted(degenerate.segments.size(), "segment", "segments") << ", "
              << counted(degenerate.points.size(), "point", "points") << "\n"
              << "  arrangement: " << r.stats.arrangement_vertices << " vertices, " << r.stats.arrangement_edges
              << " edges, " << r.stats.arrangement_faces << " faces; " << ms << " ms\n";
  }
  return kExitOk;
}

}  // namespace

Command add_boolean_command(CLI::App& app) {
  auto args = std::make_shared<BooleanArgs>();
  CLI::App* cmd = app.add_subcommand("boolean", "Union, intersection, difference or xor of two polygon files");
  cmd->footer(
      "Same inputs, formats and exit codes as `msum sum`. The result is the closure of the interior of\n"
      "op(A, B); where A and B meet in segments or points only (two squares sharing an edge), `--format\n"
      "json` lists those parts under \"tight\".\n"
      "Example: msum boolean a.geojson b.geojson --op intersection --format json");
  cmd->add_option("A", args->a, "First polygon file")->required()->type_name("FILE");
  cmd->add_option("B", args->b, "Second polygon file")->required()->type_name("FILE");
  cmd->add_option("--op", args->op, "union, intersection, difference (A minus B) or xor")->capture_default_str();
  cmd->add_option("--format", args->format,
                  "Output format: dat, wkt, geojson, json, svg [default: from the -o extension, else dat]")
      ->check(CLI::IsMember({"dat", "wkt", "geojson", "json", "svg"}));
  cmd->add_option("-o,--output", args->output, "Write the result to FILE instead of stdout")->type_name("FILE");
  args->summary_option = cmd->add_flag("--summary,!--no-summary", args->summary,
                                       "Print a human summary on stderr [default: only with -o]");
  add_input_options(*cmd, args->input);
  add_limit_options(*cmd, args->limits);
  return {cmd, [args] { return run_with_limits(args->limits, [&] { return run_boolean(*args); }); }};
}

}  // namespace msum::cli
