// SPDX-License-Identifier: Apache-2.0
// Scene options of the configuration-space and planning commands, the scene they name, and exact polygon files.
#include "app_inputs.hpp"

#include "exit_codes.hpp"
#include "msum/budget.hpp"
#include "msum/io.hpp"
#include "msum/nesting.hpp"

namespace msum::cli {

void add_scene_options(CLI::App& command, SceneOptions& options) {
  command.add_option("SCENE", options.scene, "Scene file in the discopygal JSON format (or use --robot and --obstacle)")
      ->type_name("FILE");
  command.add_option("--robot", options.robot, "The robot: one polygon file (any input format), relative to its reference point")
      ->type_name("FILE");
  command.add_option("--obstacle,--obstacles", options.obstacles, "Obstacle polygon files (any input format; repeat or list)")
      ->type_name("FILE");
  command.add_option("--start", options.start, "Start placement of the reference point, X,Y (exact numbers)")->type_name("X,Y");
  command.add_option("--goal", options.goal, "Goal placement of the reference point, X,Y (exact numbers)")->type_name("X,Y");
}

Result<RatPolygonSet> load_exact_polygons(const std::string& path) {
  const Stage reading("reading " + path);
  auto parsed = parse_polygon_file(path);
  if (!parsed) return parsed.error();
  return exact_polygons(parsed.value());
}

std::optional<Error> check_rotation_tolerance(double degrees, const std::string& what) {
  if (degrees >= kMinRotationTolerance) return std::nullopt;
  return usage_error(what + " must be at least 1e-12 (degrees; rotations are found in doubles)");
}

Result<mpq_class> parse_strip_length(const std::string& text, const std::string& what) {
  auto p = parse_exact_point(text + ",0", what);
  if (!p) return p.error();
  if (sgn(p.value().x()) <= 0) return usage_error(what + " must be positive");
  return p.value().x();
}

std::string scene_name(const SceneOptions& options) { return options.scene.empty() ? options.robot : options.scene; }

Result<Scene> load_scene(const SceneOptions& o, bool need_placements) {
  const Stage reading("reading the scene");
  std::optional<RatPoint> start, goal;
  if (!o.start.empty()) {
    auto p = parse_exact_point(o.start, "--start");
    if (!p) return p.error();
    start = p.value();
  }
  if (!o.goal.empty()) {
    auto p = parse_exact_point(o.goal, "--goal");
    if (!p) return p.error();
    goal = p.value();
  }
  if (!o.scene.empty()) {
    if (!o.robot.empty() || !o.obstacles.empty()) {
      return usage_error("give a SCENE file or --robot and --obstacle files, not both");
    }
    auto scene = parse_scene_file(o.scene);
    if (!scene) return scene.error();
    if (start) scene.value().start = *start;
    if (goal) scene.value().goal = *goal;
    return scene;
  }
  if (o.robot.empty()) return usage_error("no scene: give a SCENE file, or --robot FILE with --obstacle FILE...");
  if (need_placements && (!start || !goal)) return usage_error("a plain scene needs --start X,Y and --goal X,Y");
  return scene_from_files(o.robot, o.obstacles, start.value_or(RatPoint()), goal.value_or(RatPoint()));
}

}  // namespace msum::cli
