// SPDX-License-Identifier: Apache-2.0
// `msum decompose A --method NAME`: convex pieces of a polygon file, with the decomposition's metrics.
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

namespace msum::cli {

namespace {

struct DecomposeArgs {
  LimitOptions limits;
  std::string a, with, method, direction, format, output;
  InputOptions input;
};

std::vector<RatPolygonWithHoles> as_polygons(const std::vector<ConvexPiece>& pieces) {
  std::vector<RatPolygonWithHoles> out;
  for (const ConvexPiece& piece : pieces) out.push_back(RatPolygonWithHoles{piece, {}});
  return out;
}

std::string render(Format format, const Inputs& in, const DecomposeOutcome& d) {
  const std::vector<ConvexPiece>& pieces = d.pieces;
  switch (format) {
    case Format::Dat: return write_pieces_dat(pieces);
    case Format::Wkt: return write_wkt(as_polygons(pieces));
    case Format::GeoJson: return write_geojson(as_polygons(pieces));
    case Format::Json: return decompose_json(d);
    case Format::Svg: {
      SvgScene scene;
      scene.p = input_polygons(in.mapping, 0);
      scene.pieces_p = pieces;
      return write_svg(scene);
    }
  }
  return {};
}

void print_metrics(std::ostream& out, DecompositionMethod method, const DecompositionMetrics& m) {
  out << "method: " << msum::to_string(method) << '\n'
      << "pieces: " << m.pieces << '\n'
      << "reflex_vertices: " << m.reflex_vertices << '\n'
      << "steiner_points: " << m.steiner_points << '\n'
      << "chords: " << m.chords << '\n'
      << "max_piece_size: " << m.max_piece_size << '\n'
      << "degree_squares: " << m.degree_squares << '\n'
      << "max_degree: " << m.max_degree << '\n'
      << "chord_length: " << m.chord_length << '\n'
      << "ms: " << m.milliseconds << '\n';
}

int run_decompose(const DecomposeArgs& args) {
  auto method = parse_decomposition_method(args.method);
  if (!method) return report(method.error());
  DecompositionOptions options;
  options.method = method.value();
  if (!args.direction.empty()) {
    auto d = parse_direction(args.direction);
    if (!d) return report(d.error());
    options.direction = d.value();
  }
  auto format = choose_format(args.format, args.output, Format::Dat);
  if (!format) return report(format.error());
  if (!args.with.empty() && options.method != DecompositionMethod::Mixed) {
    return report(kExitUsage, "--with names the partner of --method mixed; it means nothing for " + args.method);
  }
  std::vector<std::string> specs{args.a};
  if (!args.with.empty()) specs.push_back(args.with);
  LoadOptions load;
  auto inputs = load_inputs(specs, args.input, load);
  if (!inputs) return report(inputs.error());
  const Inputs& in = inputs.value();
  if (args.input.snap) report_snapping(in);

  auto outcome = compute_decompose(in, options);
  if (!outcome) return report(outcome.error());
  const Stage writing("writing the output");
  const DecomposeOutcome& d = outcome.value();
  if (int rc = write_output(args.output, render(format.value(), in, d)); rc != kExitOk) return rc;
  print_metrics(args.output.empty() ? std::cerr : std::cout, options.method, d.metrics);
  return kExitOk;
}

}  // namespace

Command add_decompose_command(CLI::App& app) {
  auto args = std::make_shared<DecomposeArgs>();
  CLI::App* cmd = app.add_subcommand("decompose", "Convex decomposition of a polygon file, with its metrics");
  cmd->footer(
      "Writes the pieces (default: dat, the piece count then each piece exactly) to stdout or -o FILE, and the\n"
      "piece count and metrics to stderr (to stdout when -o is given).\n"
      "Example: msum decompose comb.dat --method slab --direction 1,0 --format svg -o pieces.svg");
  cmd->add_option("A", args->a, "Polygon file")->required()->type_name("FILE");
  cmd->add_option("--method", args->method, "Decomposition: " + decomposition_names())
      ->required()
      ->type_name("NAME");
  cmd->add_option("--direction", args->direction, "Chord direction DX,DY for the slab decomposition (default 0,1)")
      ->type_name("DX,DY");
  cmd->add_option("--with", args->with,
                  "With --method mixed: the other operand B of the sum; A is decomposed to minimise the mixed "
                  "cost of A + B (without --with, of A + A)")
      ->type_name("FILE");
  cmd->add_option("--format", args->format,
                  "Output format: dat, json (exact, with metrics), wkt, geojson, svg "
                  "[default: from the -o extension, else dat]")
      ->check(CLI::IsMember({"dat", "wkt", "geojson", "json", "svg"}));
  cmd->add_option("-o,--output", args->output, "Write the pieces to FILE instead of stdout")->type_name("FILE");
  add_input_options(*cmd, args->input);
  add_limit_options(*cmd, args->limits);
  return {cmd, [args] { return run_with_limits(args->limits, [&] { return run_decompose(*args); }); }};
}

}  // namespace msum::cli
