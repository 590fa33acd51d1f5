// SPDX-License-Identifier: Apache-2.0
// `msum contain P Q`: every translation t with Q + t inside P (the inner-fit region), exact fits included.
#include <iostream>
#include <memory>

#include "app_inputs.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "limits.hpp"
#include "method_options.hpp"
#include "msum/apps.hpp"
#include "msum/io.hpp"
#include "output.hpp"
#include "stopwatch.hpp"

namespace msum::cli {

namespace {

struct ContainArgs {
  LimitOptions limits;
  std::string p, q;
  MethodOptions method;
  bool one = false;
  std::string format, output;
  bool summary = false;
  CLI::Option* summary_option = nullptr;
};

std::string render(Format format, const Containment& c, const RatPolygonSet& p, const RatPolygonSet& q) {
  switch (format) {
    case Format::Dat: return write_dat(c.region);
    case Format::Wkt: return write_wkt(c.region, &c.degenerate);
    case Format::GeoJson: return write_geojson(c.region, &c.degenerate);
    case Format::Json: return write_json(c.region, nullptr, &c.degenerate);
    case Format::Svg: {
      SvgScene picture;
      picture.q_name = "Q at one placement";
      picture.sum_name = "inner-fit region";
      picture.p = p;
      if (auto t = c.one()) picture.q = translated(q, *t);
      picture.sum = c.region;
      picture.tight = c.degenerate;
      return write_svg(picture);
    }
  }
  return {};
}

int run_contain(const ContainArgs& args) {
  auto options = to_sum_options(args.method);
  if (!options) return report(options.error());
  auto format = choose_format(args.format, args.output, args.one ? Format::Json : Format::Dat);
  if (!format) return report(format.error());
  if (args.one && format.value() != Format::Json && format.value() != Format::Svg) {
    return report(kExitUsage, "msum contain --one writes json or svg, not " + std::string(to_string(format.value())));
  }
  auto p = load_exact_polygons(args.p);
  if (!p) return report(p.error());
  auto q = load_exact_polygons(args.q);
  if (!q) return report(q.error());
  Stopwatch clock;
  auto result = containment(p.value(), q.value(), options.value());
  if (!result) return report(result.error());
  const double ms = clock.milliseconds();
  const Containment& c = result.value();
  {
    const Stage writing("writing the output");
    const std::string text = args.one && format.value() != Format::Svg ? write_placement_json(c.one())
                                                                        : render(format.value(), c, p.value(), q.value());
    if (int rc = write_output(args.output, text); rc != kExitOk) return rc;
  }
  const bool summary = args.summary_option->count() > 0 ? args.summary : !args.output.empty();
  if (summary) {
    std::cerr << "msum contain " << args.p << " " << args.q << '\n'
              << "  inner-fit region: " << c.region.size() << (c.region.size() == 1 ? " polygon" : " polygons")
              << "; exact fits: " << counted(c.degenerate.segments.size(), "segment", "segments") << ", "
              << counted(c.degenerate.points.size(), "point", "points") << "; " << ms << " ms\n";
  }
  return kExitOk;
}

}  // namespace

Command add_contain_command(CLI::App& app) {
  auto args = std::make_shared<ContainArgs>();
  CLI::App* cmd = app.add_subcommand("contain", "Every translation t with Q + t inside P (the inner-fit region)");
  cmd->footer(
      "Q is placed by its own coordinates: t moves Q's origin. Where Q fits P exactly the region has\n"
      "no area there: those placements (a point, a segment) are written as the tight set (every format\n"
      "but dat). --one prints one placement, {\"fits\": true, \"placement\": [\"x\", \"y\"]}, or {\"fits\": false}.\n"
      "Example: msum contain room.wkt table.wkt --format json");
  cmd->add_option("P", args->p, "The container polygon file")->required()->type_name("FILE");
  cmd->add_option("Q", args->q, "The polygon file to place inside P")->required()->type_name("FILE");
  cmd->add_flag("--one", args->one, "Print one placement (the lexicographically smallest), or that there is none");
  cmd->add_option("--format", args->format,
                  "Output format: dat, wkt, geojson, json, svg [default: from the -o extension, else dat; json with --one]")
      ->check(CLI::IsMember({"dat", "wkt", "geojson", "json", "svg"}));
  cmd->add_option("-o,--output", args->output, "Write the result to FILE instead of stdout")->type_name("FILE");
  args->summary_option = cmd->add_flag("--summary,!--no-summary", args->summary,
                                       "Print a human summary on stderr [default: only with -o]");
  add_method_options(*cmd, args->method);
  add_limit_options(*cmd, args->limits);
  return {cmd, [args] { return run_with_limits(args->limits, [&] { return run_contain(*args); }); }};
}

}  // namespace msum::cli
