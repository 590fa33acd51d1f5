// SPDX-License-Identifier: Apache-2.0
// `msum separate P Q`: the shortest translation of Q after which P and Q have disjoint interiors.
#include <iostream>
#include <memory>

#include "app_inputs.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "limits.hpp"
#include "msum/apps.hpp"
#include "msum/io.hpp"
#include "output.hpp"
#include "stopwatch.hpp"

namespace msum::cli {

namespace {

struct SeparateArgs {
  LimitOptions limits;
  std::string p, q, direction;
  std::string format, output;
  bool summary = false;
  CLI::Option* summary_option = nullptr;
};

std::string render_svg(const Separation& s, const RatPolygonSet& p, const RatPolygonSet& q) {
  SvgScene picture;
  picture.q_name = "Q moved by v";
  picture.sum_name = "P + (-Q)";
  picture.p = p;
  picture.q = translated(q, s.vector);
  picture.sum = s.space.forbidden;
  picture.tight = s.space.tight;
  picture.path = {RatPoint(0, 0), s.vector};
  picture.markers = {RatPoint(0, 0)};
  return write_svg(picture);
}

int run_separate(const SeparateArgs& args) {
  // The sum runs with its defaults (auto): --direction names the separation's direction here, not
  // the slab decompositions' of `msum sum`.
  const SumOptions options;
  auto format = choose_format(args.format, args.output, Format::Json);
  if (!format) return report(format.error());
  if (format.value() != Format::Json && format.value() != Format::Svg) {
    return report(kExitUsage, "msum separate writes json or svg, not " + std::string(to_string(format.value())));
  }
  std::optional<RatPoint> direction;
  if (!args.direction.empty()) {
    auto d = parse_exact_point(args.direction, "--direction");
    if (!d) return report(d.error());
    if (d.value() == RatPoint(0, 0)) return report(kExitUsage, "--direction must not be 0,0");
    direction = d.value();
  }
  auto p = load_exact_polygons(args.p);
  if (!p) return report(p.error());
  auto q = load_exact_polygons(args.q);
  if (!q) return report(q.error());
  Stopwatch clock;
  auto result = direction ? separation_along(p.value(), q.value(), *direction, options)
                          : separation(p.value(), q.value(), options);
  if (!result) return report(result.error());
  const double ms = clock.milliseconds();
  const Separation& s = result.value();
  {
    const Stage writing("writing the output");
    const std::string text = format.value() == Format::Json ? write_separation_json(s, direction ? &*direction : nullptr)
                                                            : render_svg(s, p.value(), q.value());
    if (int rc = write_output(args.output, text); rc != kExitOk) return rc;
  }
  const bool summary = args.summary_option->count() > 0 ? args.summary : !args.output.empty();
  if (summary) {
    std::cerr << "msum separate " << args.p << " " << args.q << '\n'
              << "  " << (s.overlapping ? "overlapping; " : "already apart; ") << "v = (" << s.vector.x().get_str() << ", "
              << s.vector.y().get_str() << "), |v|^2 = " << s.length2.get_str() << "; " << ms << " ms\n";
  }
  return kExitOk;
}

}  // namespace

Command add_separate_command(CLI::App& app) {
  auto args = std::make_shared<SeparateArgs>();
  CLI::App* cmd = app.add_subcommand("separate", "The shortest translation of Q that separates it from P (penetration depth)");
  cmd->footer(
      "v is exact: {\"overlapping\": true, \"vector\": [\"x\", \"y\"], \"length2\": \"p/q\", \"length\": ...};\n"
      "v = 0 when the interiors of P and Q are already disjoint (touching is apart). With --direction\n"
      "DX,DY, the least t >= 0 with int(P) and int(Q + t (DX, DY)) disjoint: v = t (DX, DY).\n"
      "Example: msum separate a.wkt b.wkt --direction 1,0");
  cmd->add_option("P", args->p, "The polygon file that stays")->required()->type_name("FILE");
  cmd->add_option("Q", args->q, "The polygon file that moves")->required()->type_name("FILE");
  cmd->add_option("--direction", args->direction, "Separate along this direction only (exact numbers)")->type_name("DX,DY");
  cmd->add_option("--format", args->format, "Output format: json or svg [default: from the -o extension, else json]")
      ->check(CLI::IsMember({"json", "svg"}));
  cmd->add_option("-o,--output", args->output, "Write the result to FILE instead of stdout")->type_name("FILE");
  args->summary_option = cmd->add_flag("--summary,!--no-summary", args->summary,
                                       "Print a human summary on stderr [default: only with -o]");
  add_limit_options(*cmd, args->limits);
  return {cmd, [args] { return run_with_limits(args->limits, [&] { return run_separate(*args); }); }};
}

}  // namespace msum::cli
