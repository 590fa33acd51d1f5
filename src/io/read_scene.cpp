// SPDX-License-Identifier: Apache-2.0
// Reader for motion-planning scenes in the discopygal JSON format, with exact numbers.
//
// {"obstacles": [{"__class__": "ObstaclePolygon", "poly": [[x, y], ...]}, ...], "robots":
// [{"__class__": "RobotPolygon", "poly": [[x, y], ...], "start": [x, y], "end": [x, y]}]}: the
// robot's vertices are relative to its reference point. One robot, polygon obstacles only: disc
// obstacles and disc or rod robots, which msum's polygonal sums cannot take, are refused.
#include "io/json_tree.hpp"
#include "io/read_internal.hpp"
#include "msum/apps.hpp"

namespace msum {

namespace {

using detail::Node;

class SceneReader {
 public:
  explicit SceneReader(const std::string& file) : file_(file) {}

  Result<Scene> read(const Node& root) {
    Scene scene;
    if (auto e = expect(&root, Node::Kind::Object, "$")) return *e;
    const Node* robots = root.member("robots");
    if (!robots) return fail("the scene has no \"robots\": msum plans for one polygonal robot");
    if (auto e = expect(robots, Node::Kind::Array, "$.robots")) return *e;
    if (robots->items.empty()) return fail("the scene has no robot ($.robots is empty)");
    if (robots->items.size() > 1) {
      return fail("the scene has " + std::to_string(robots->items.size()) +
                      " robots; msum plans for one (translational motion of a single polygonal robot)",
                  -1, ErrorCode::Unsupported);
    }
    const Node& robot = robots->items[0];
    if (auto e = expect_class(robot, "$.robots[0]", "RobotPolygon")) return *e;
    auto ring = read_poly(robot, "$.robots[0]", -1);
    if (!ring) return ring.error();
    auto valid = validate(std::move(ring.value()), -1, "the robot");
    if (!valid) return valid.error();
    scene.robot.push_back(std::move(valid.value()));
    if (auto e = read_point(robot.member("start"), "$.robots[0].start", scene.start)) return *e;
    if (auto e = read_point(robot.member("end"), "$.robots[0].end", scene.goal)) return *e;

    const Node* obstacles = root.member("obstacles");
    if (obstacles) {
      if (auto e = expect(obstacles, Node::Kind::Array, "$.obstacles")) return *e;
      for (std::size_t k = 0; k < obstacles->items.size(); ++k) {
        const std::string path = "$.obstacles[" + std::to_string(k) + "]";
        const int index = static_cast<int>(k);
        if (auto e = expect_class(obstacles->items[k], path, "ObstaclePolygon", index)) return *e;
        auto poly = read_poly(obstacles->items[k], path, index);
        if (!poly) return poly.error();
        auto obstacle = validate(std::move(poly.value()), index, "obstacle " + std::to_string(k));
        if (!obstacle) return obstacle.error();
        scene.obstacles.push_back(std::move(obstacle.value()));
      }
    }
    return scene;
  }

 private:
  Error fail(std::string message, int polygon = -1, ErrorCode code = ErrorCode::Syntax, int vertex = -1) const {
    return detail::read_error(file_, std::move(message), polygon, -1, vertex, code);
  }

  std::optional<Error> expect(const Node* n, Node::Kind kind, const std::string& path, int polygon = -1) const {
    if (!n) return fail("missing " + path, polygon);
    if (n->kind != kind) {
      return fail("expected " + std::string(detail::kind_name(kind)) + " at " + path + ", found " +
                      detail::kind_name(n->kind),
                  polygon);
    }
    return std::nullopt;
  }

  std::optional<Error> expect_class(const Node& n, const std::string& path, const char* wanted, int polygon = -1) const {
    if (auto e = expect(&n, Node::Kind::Object, path, polygon)) return e;
    const Node* c = n.member("__class__");
    if (!c || c->kind != Node::Kind::String) return std::nullopt;  // the class is optional
    if (c->text == wanted) return std::nullopt;
    return fail(path + " is of class " + c->text + "; msum takes only " + wanted +
                    (c->text.find("Disc") != std::string::npos ? " (discs have curved boundaries, which exact polygonal sums cannot represent)"
                                                                : ""),
                polygon, ErrorCode::Unsupported);
  }

  std::optional<Error> read_point(const Node* n, const std::string& path, RatPoint& out, int polygon = -1,
                                  int vertex = -1) const {
    if (auto e = expect(n, Node::Kind::Array, path, polygon)) return e;
    if (n->items.size() != 2) {
      return fail("expected [x, y] at " + path + ", found " + std::to_string(n->items.size()) + " numbers", polygon,
                  ErrorCode::Syntax, vertex);
    }
    mpq_class xy[2];
    for (std::size_t k = 0; k < 2; ++k) {
      const std::string cpath = path + "[" + std::to_string(k) + "]";
      if (auto e = expect(&n->items[k], Node::Kind::Number, cpath, polygon)) return e;
      detail::ExactNumber x = detail::parse_exact_number(n->items[k].text);
      if (!x.value) {
        return fail("number '" + detail::token_excerpt(n->items[k].text) + "' at " + cpath + ": " + x.problem, polygon,
                    x.code, vertex);
      }
      xy[k] = std::move(*x.value);
    }
    out = RatPoint(std::move(xy[0]), std::move(xy[1]));
    return std::nullopt;
  }

  // The "poly" ring; a closing vertex that repeats the first is dropped.
  Result<RatRing> read_poly(const Node& n, const std::string& path, int polygon) const {
    const Node* poly = n.member("poly");
    const std::string ppath = path + ".poly";
    if (auto e = expect(poly, Node::Kind::Array, ppath, polygon)) return *e;
    RatRing ring;
    for (std::size_t v = 0; v < poly->items.size(); ++v) {
      RatPoint p;
      if (auto e = read_point(&poly->items[v], ppath + "[" + std::to_string(v) + "]", p, polygon, static_cast<int>(v))) {
        return *e;
      }
      ring.push_back(std::move(p));
    }
    if (ring.size() > 3 && ring.front() == ring.back()) ring.pop_back();
    return ring;
  }

  Result<RatPolygonWithHoles> validate(RatRing ring, int polygon, const std::string& what) const {
    std::vector<RatRing> rings;
    rings.push_back(std::move(ring));
    auto p = from_rat_rings(std::move(rings));
    if (p) return p;
    Error e = p.error();
    e.file = file_;
    e.polygon = polygon;
    e.ring = -1;  // a scene polygon has one ring
    e.message = what + ": " + e.message;
    return e;
  }

  const std::string& file_;
};

}  // namespace

Result<Scene> parse_scene_text(std::string_view text, const std::string& file_name) {
  auto root = detail::parse_json_tree(text, file_name);
  if (!root) return root.error();
  return SceneReader(file_name).read(root.value());
}

Result<RatPolygonSet> exact_polygons(const ParsedInput& input) {
  if (!input.points.empty()) {
    return detail::read_error(input.file, "a point or a segment where polygons are expected", -1, -1, -1,
                              ErrorCode::Unsupported);
  }
  if (input.polygons.empty()) return detail::read_error(input.file, "no polygon in the input", -1, -1, -1, ErrorCode::EmptyRing);
  RatPolygonSet out;
  for (std::size_t p = 0; p < input.polygons.size(); ++p) {
    Result<RatPolygonWithHoles> polygon = from_rat_rings(input.polygons[p]);
    if (!polygon) {
      Error e = polygon.error();
      e.file = input.file;
      e.polygon = static_cast<int>(p);
      return e;
    }
    out.push_back(std::move(polygon).value());
  }
  return out;
}

Result<RatPoint> parse_exact_point(std::string_view text, const std::string& what) {
  const std::size_t comma = text.find(',');
  if (comma == std::string_view::npos || text.find(',', comma + 1) != std::string_view::npos) {
    return detail::read_error(what, "expected X,Y (two exact numbers), found '" + detail::token_excerpt(text) + "'");
  }
  mpq_class xy[2];
  const std::string_view parts[2] = {text.substr(0, comma), text.substr(comma + 1)};
  for (int k = 0; k < 2; ++k) {
    detail::ExactNumber x = detail::parse_exact_number(parts[k]);
    if (!x.value) {
      return detail::read_error(what, "number '" + detail::token_excerpt(parts[k]) + "': " + x.problem, -1, -1, -1, x.code);
    }
    xy[k] = std::move(*x.value);
  }
  return RatPoint(std::move(xy[0]), std::move(xy[1]));
}

Result<Scene> scene_from_inputs(const ParsedInput& robot, const std::vector<ParsedInput>& obstacles, const RatPoint& start,
                                const RatPoint& goal) {
  Scene scene;
  auto robot_set = exact_polygons(robot);
  if (!robot_set) return robot_set.error();
  if (robot_set.value().size() != 1) {
    return detail::read_error(robot.file, "the robot is one polygon; the file holds " + std::to_string(robot_set.value().size()),
                              -1, -1, -1, ErrorCode::Unsupported);
  }
  scene.robot = std::move(robot_set.value());
  for (const ParsedInput& parsed : obstacles) {
    auto set = exact_polygons(parsed);
    if (!set) return set.error();
    for (RatPolygonWithHoles& p : set.value()) scene.obstacles.push_back(std::move(p));
  }
  scene.start = start;
  scene.goal = goal;
  return scene;
}

Result<Scene> scene_from_files(const std::string& robot, const std::vector<std::string>& obstacles,
                               const RatPoint& start, const RatPoint& goal) {
  auto parsed_robot = parse_polygon_file(robot);
  if (!parsed_robot) return parsed_robot.error();
  std::vector<ParsedInput> parsed_obstacles;
  for (const std::string& file : obstacles) {
    auto parsed = parse_polygon_file(file);
    if (!parsed) return parsed.error();
    parsed_obstacles.push_back(std::move(parsed.value()));
  }
  return scene_from_inputs(parsed_robot.value(), parsed_obstacles, start, goal);
}

Result<Scene> parse_scene_file(const std::string& path) {
  auto text = detail::read_whole_file(path);
  if (!text) return text.error();
  return parse_scene_text(text.value(), path);
}

}  // namespace msum
