// SPDX-License-Identifier: Apache-2.0
// Inputs of the application commands: the scene options of `msum cspace` and `msum plan` (a
// discopygal scene file, or the robot and obstacle files with start and goal on the command
// line), and exact polygon files for `msum contain` and `msum separate`.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "msum/apps.hpp"

namespace msum::cli {

struct SceneOptions {
  std::string scene;                   ///< SCENE.json (discopygal format)
  std::string robot;                   ///< --robot FILE
  std::vector<std::string> obstacles;  ///< --obstacle FILE (repeatable)
  std::string start, goal;             ///< --start X,Y and --goal X,Y
};

/// Registers SCENE, --robot, --obstacle, --start and --goal.
void add_scene_options(CLI::App& command, SceneOptions& options);

/// Reads the scene that the options name. --start and --goal replace a scene file's own;
/// `need_placements`: a plain scene must give both. Errors are library errors (ErrorCode
/// Unsupported for contradictory options).
Result<Scene> load_scene(const SceneOptions& options, bool need_placements);

/// The name of the scene in messages: the scene file, or the robot file.
std::string scene_name(const SceneOptions& options);

/// A polygon file of any input format, every polygon validated as exact rationals (the apps take
/// any rational input; the sums map it onto a grid themselves where one fits).
Result<RatPolygonSet> load_exact_polygons(const std::string& path);

/// The NFP rotation tolerance (degrees) checked: at least kMinRotationTolerance; otherwise a usage
/// error naming `what` ("--tolerance", or the API's option).
std::optional<Error> check_rotation_tolerance(double degrees, const std::string& what);
/// An NFP strip length: one exact positive number (as parse_exact_point reads a coordinate);
/// errors name `what`.
Result<mpq_class> parse_strip_length(const std::string& text, const std::string& what);

}  // namespace msum::cli
