// SPDX-License-Identifier: Apache-2.0
// `msum plan SCENE`: a path for a translating robot from start to goal in the closed free space.
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "limits.hpp"
#include "method_options.hpp"
#include "msum/apps.hpp"
#include "msum/io.hpp"
#include "output.hpp"
#include "app_inputs.hpp"

namespace msum::cli {

namespace {

struct PlanArgs {
  LimitOptions limits;
  SceneOptions scene;
  MethodOptions method;
  bool shortest = false;
  std::string format, output;
  bool summary = false;
  CLI::Option* summary_option = nullptr;
};

std::string render_svg(const PlanResult& r, const Scene& scene) {
  SvgScene picture;
  picture.p_name = "obstacles";
  picture.q_name = "robot";
  picture.sum_name = "C-obstacles";
  picture.p = scene.obstacles;
  picture.sum = r.space.forbidden;
  picture.tight = r.space.tight;
  for (const RatPoint& z : {scene.start, scene.goal}) {
    for (RatPolygonWithHoles& p : translated(scene.robot, z)) picture.placements.push_back(std::move(p));
  }
  picture.markers = {scene.start, scene.goal};
  if (r.reachable) {
    picture.path = r.path;
  } else {
    picture.free_region = r.start_component;
    picture.free_degenerate = r.start_component_degenerate;
    picture.free_region_unbounded = r.start_component_unbounded;
  }
  return write_svg(picture);
}

int run_plan(const PlanArgs& args) {
  auto options = to_sum_options(args.method);
  if (!options) return report(options.error());
  auto format = choose_format(args.format, args.output, Format::Json);
  if (!format) return report(format.error());
  if (format.value() != Format::Json && format.value() != Format::Svg) {
    return report(kExitUsage, "msum plan writes json or svg, not " + std::string(to_string(format.value())));
  }
  auto scene = load_scene(args.scene, true);
  if (!scene) return report(scene.error());
  PlanOptions plan;
  plan.shortest = args.shortest;
  plan.sum = options.value();
  auto result = plan_path(scene.value(), plan);
  if (!result) {
    Error e = result.error();
    if (e.file.empty()) e.file = scene_name(args.scene);
    return report(e);
  }
  const PlanResult& r = result.value();
  {
    const Stage writing("writing the output");
    const std::string text =
        format.value() == Format::Json ? write_plan_json(r, scene.value(), args.shortest) : render_svg(r, scene.value());
    if (int rc = write_output(args.output, text); rc != kExitOk) return rc;
  }
  const bool summary = args.summary_option->count() > 0 ? args.summary : !args.output.empty();
  if (summary) {
    std::cerr << "msum plan " << scene_name(args.scene) << (args.shortest ? " --shortest" : "") << '\n';
    if (r.reachable) {
      std::cerr << "  reachable: a path of " << r.path.size() - 1 << (r.path.size() == 2 ? " segment" : " segments")
                << ", length " << r.length << '\n';
    } else {
      std::cerr << "  unreachable: the goal is not in the start's free-space component\n";
    }
    std::cerr << "  C-obstacles: " << counted(r.space.forbidden.size(), "polygon", "polygons")
              << ", tight set: " << counted(r.space.tight.segments.size(), "segment", "segments") << ", "
              << counted(r.space.tight.points.size(), "point", "points") << "; " << r.stats.ms_cspace << " ms\n"
              << "  search: " << r.stats.nodes << " nodes, " << r.stats.visibility_tests << " visibility tests; "
              << r.stats.ms_free_space + r.stats.ms_search << " ms\n";
  }
  return kExitOk;
}

}  // namespace

Command add_plan_command(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand("plan", "A collision-free path for a translating robot (contact allowed)");
  cmd->footer(
      "The robot may touch obstacles but never overlap their interiors, so a path may run along a\n"
      "zero-width passage (a gate exactly as wide as the robot) and end in an exact-fit pocket.\n"
      "JSON: {\"reachable\": true, \"path\": [[\"x\", \"y\"], ...], \"length\": ...} with exact coordinates;\n"
      "an unreachable goal is {\"reachable\": false} with exit status 0 (the SVG shows the start's\n"
      "free-space component). A start or goal where the robot overlaps an obstacle is exit status 3.\n"
      "Examples: msum plan scene.json --shortest\n"
      "          msum plan --robot robot.wkt --obstacle walls.dat --start 0,0 --goal 10,1/2 --format svg -o plan.svg");
  add_scene_options(*cmd, args->scene);
  cmd->add_flag("--shortest", args->shortest, "The Euclidean shortest path (lengths compared exactly)");
  cmd->add_option("--format", args->format, "Output format: json or svg [default: from the -o extension, else json]")
      ->check(CLI::IsMember({"json", "svg"}));
  cmd->add_option("-o,--output", args->output, "Write the result to FILE instead of stdout")->type_name("FILE");
  args->summary_option = cmd->add_flag("--summary,!--no-summary", args->summary,
                                       "Print a human summary on stderr [default: only with -o]");
  add_method_options(*cmd, args->method);
  add_limit_options(*cmd, args->limits);
  return {cmd, [args] { return run_with_limits(args->limits, [&] { return run_plan(*args); }); }};
}

}  // namespace msum::cli
