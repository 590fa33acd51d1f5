// SPDX-License-Identifier: Apache-2.0
// `msum cspace SCENE`: the configuration-space obstacles of a translating robot, with the tight set.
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
#include "stopwatch.hpp"

namespace msum::cli {

namespace {

struct CspaceArgs {
  LimitOptions limits;
  SceneOptions scene;
  MethodOptions method;
  std::string format, output;
  bool summary = false;
  CLI::Option* summary_option = nullptr;
};

std::string render(Format format, const ConfigurationSpace& c, const Scene& scene) {
  switch (format) {
    case Format::Dat: return write_dat(c.forbidden);
    case Format::Wkt: return write_wkt(c.forbidden, &c.tight);
    case Format::GeoJson: return write_geojson(c.forbidden, &c.tight);
    case Format::Json: return write_json(c.forbidden, &c.stats, &c.tight);
    case Format::Svg: {
      SvgScene picture;
      picture.p_name = "obstacles";
      picture.q_name = "robot at the start";
      picture.sum_name = "C-obstacles";
      picture.p = scene.obstacles;
      picture.q = translated(scene.robot, scene.start);
      picture.sum = c.forbidden;
      picture.tight = c.tight;
      return write_svg(picture);
    }
  }
  return {};
}

int run_cspace(const CspaceArgs& args) {
  auto options = to_sum_options(args.method);
  if (!options) return report(options.error());
  auto format = choose_format(args.format, args.output, Format::Dat);
  if (!format) return report(format.error());
  auto scene = load_scene(args.scene, false);
  if (!scene) return report(scene.error());
  Stopwatch clock;
  auto space = configuration_space(scene.value().obstacles, scene.value().robot, options.value());
  if (!space) return report(space.error());
  const double ms = clock.milliseconds();
  const ConfigurationSpace& c = space.value();
  {
    const Stage writing("writing the output");
    if (int rc = write_output(args.output, render(format.value(), c, scene.value())); rc != kExitOk) return rc;
  }
  const bool summary = args.summary_option->count() > 0 ? args.summary : !args.output.empty();
  if (summary) {
    std::cerr << "msum cspace " << scene_name(args.scene) << '\n'
              << "  obstacles: " << scene.value().obstacles.size() << " (united: " << c.obstacles.size()
              << (c.obstacles.size() == 1 ? " polygon)" : " polygons)") << "\n  C-obstacles: " << c.forbidden.size()
              << (c.forbidden.size() == 1 ? " polygon" : " polygons") << ", " << c.stats.output_vertices << " vertices, "
              << counted(c.stats.holes, "hole", "holes") << "; tight set: " << counted(c.tight.segments.size(), "segment", "segments")
              << ", " << counted(c.tight.points.size(), "point", "points") << "; " << ms << " ms\n";
  }
  return kExitOk;
}

}  // namespace

Command add_cspace_command(CLI::App& app) {
  auto args = std::make_shared<CspaceArgs>();
  CLI::App* cmd = app.add_subcommand("cspace", "Configuration-space obstacles of a translating robot: obstacles + (-robot)");
  cmd->footer(
      "The robot at placement z overlaps an obstacle's interior exactly when z lies inside the\n"
      "C-obstacles and off their tight set: placements where the robot touches obstacles on both sides\n"
      "(a gate exactly as wide as the robot) are free. The tight set is written in every format but dat.\n"
      "Examples: msum cspace scene.json --format svg -o cspace.svg\n"
      "          msum cspace --robot robot.wkt --obstacle walls.geojson --format json");
  add_scene_options(*cmd, args->scene);
  cmd->add_option("--format", args->format,
                  "Output format: dat, wkt, geojson, json, svg [default: from the -o extension, else dat]")
      ->check(CLI::IsMember({"dat", "wkt", "geojson", "json", "svg"}));
  cmd->add_option("-o,--output", args->output, "Write the result to FILE instead of stdout")->type_name("FILE");
  args->summary_option = cmd->add_flag("--summary,!--no-summary", args->summary,
                                       "Print a human summary on stderr [default: only with -o]");
  add_method_options(*cmd, args->method);
  add_limit_options(*cmd, args->limits);
  return {cmd, [args] { return run_with_limits(args->limits, [&] { return run_cspace(*args); }); }};
}

}  // namespace msum::cli
