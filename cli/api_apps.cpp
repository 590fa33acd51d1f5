// SPDX-License-Identifier: Apache-2.0
// The API's application routes (cspace, plan, contain, separate, nfp): the inputs as texts, the
// options as the verbs' flags, and exactly the JSON that the verbs print with --format json.
#include <sstream>
#include <string_view>
#include <vector>

#include "api_request.hpp"
#include "app_inputs.hpp"
#include "limits.hpp"
#include "msum/apps.hpp"
#include "msum/nesting.hpp"

namespace msum::cli::api {

namespace {

Result<ParsedInput> parse_input(const NamedText& t) { return parse_polygon_text(t.text, t.name, t.name); }

Result<RatPolygonSet> exact_input(const NamedText& t) {
  auto parsed = parse_input(t);
  if (!parsed) return parsed.error();
  return exact_polygons(parsed.value());
}

bool is_scene_name(std::string_view name) {
  return name.size() >= 5 && name.compare(name.size() - 5, 5, ".json") == 0;
}

// One input named *.json: a discopygal scene; otherwise the robot's file and then the obstacles'
// (as msum plan --robot and --obstacle). "start" and "goal" ("X,Y") replace a scene's own.
Result<Scene> read_scene(const json& request, OptionReader& o, bool need_placements) {
  const std::vector<NamedText> texts = read_inputs(request, 1, SIZE_MAX, false);
  const std::string start_text = o.text("start"), goal_text = o.text("goal");
  std::optional<RatPoint> start, goal;
  if (!start_text.empty()) {
    auto p = parse_exact_point(start_text, "option \"start\"");
    if (!p) return p.error();
    start = p.value();
  }
  if (!goal_text.empty()) {
    auto p = parse_exact_point(goal_text, "option \"goal\"");
    if (!p) return p.error();
    goal = p.value();
  }
  if (texts.size() == 1 && is_scene_name(texts[0].name)) {
    auto scene = parse_scene_text(texts[0].text, texts[0].name);
    if (!scene) return scene.error();
    if (start) scene.value().start = *start;
    if (goal) scene.value().goal = *goal;
    return scene;
  }
  if (need_placements && (!start || !goal))
    return usage_error("a plain scene (the robot's input, then the obstacles') needs options \"start\" and \"goal\"");
  auto robot = parse_input(texts[0]);
  if (!robot) return robot.error();
  std::vector<ParsedInput> obstacles;
  for (std::size_t i = 1; i < texts.size(); ++i) {
    auto parsed = parse_input(texts[i]);
    if (!parsed) return parsed.error();
    obstacles.push_back(std::move(parsed.value()));
  }
  return scene_from_inputs(robot.value(), obstacles, start.value_or(RatPoint()), goal.value_or(RatPoint()));
}

}  // namespace

ApiResponse cspace_request(const json& request) {
  OptionReader o(request);
  auto options = read_sum_options(o);
  auto scene = read_scene(request, o, false);
  o.finish();
  if (!options) return error_response(options.error());
  if (!scene) return error_response(scene.error());
  auto space = configuration_space(scene.value().obstacles, scene.value().robot, options.value());
  if (!space) return error_response(space.error());
  const ConfigurationSpace& c = space.value();
  return {200, write_json(c.forbidden, &c.stats, &c.tight)};
}

ApiResponse plan_request(const json& request) {
  OptionReader o(request);
  auto options = read_sum_options(o);
  const bool shortest = o.flag("shortest");
  auto scene = read_scene(request, o, true);
  o.finish();
  if (!options) return error_response(options.error());
  if (!scene) return error_response(scene.error());
  PlanOptions plan;
  plan.shortest = shortest;
  plan.sum = options.value();
  auto result = plan_path(scene.value(), plan);
  if (!result) return error_response(result.error());
  return {200, write_plan_json(result.value(), scene.value(), shortest)};
}

ApiResponse contain_request(const json& request) {
  const std::vector<NamedText> texts = read_inputs(request, 2, 2, false);
  OptionReader o(request);
  auto options = read_sum_options(o);
  const bool one = o.flag("one");
  o.finish();
  if (!options) return error_response(options.error());
  auto p = exact_input(texts[0]);
  if (!p) return error_response(p.error());
  auto q = exact_input(texts[1]);
  if (!q) return error_response(q.error());
  auto result = containment(p.value(), q.value(), options.value());
  if (!result) return error_response(result.error());
  const Containment& c = result.value();
  return {200, one ? write_placement_json(c.one()) : write_json(c.region, nullptr, &c.degenerate)};
}

ApiResponse separate_request(const json& request) {
  const std::vector<NamedText> texts = read_inputs(request, 2, 2, false);
  OptionReader o(request);
  auto options = read_sum_options(o, false);  // "direction" is the separation's, as in msum separate
  const std::string direction_text = o.text("direction");
  o.finish();
  if (!options) return error_response(options.error());
  std::optional<RatPoint> direction;
  if (!direction_text.empty()) {
    auto d = parse_exact_point(direction_text, "option \"direction\"");
    if (!d) return error_response(d.error());
    if (d.value() == RatPoint(0, 0)) return error_response(usage_error("option \"direction\" must not be 0,0"));
    direction = d.value();
  }
  auto p = exact_input(texts[0]);
  if (!p) return error_response(p.error());
  auto q = exact_input(texts[1]);
  if (!q) return error_response(q.error());
  auto result = direction ? separation_along(p.value(), q.value(), *direction, options.value())
                          : separation(p.value(), q.value(), options.value());
  if (!result) return error_response(result.error());
  return {200, write_separation_json(result.value(), direction ? &*direction : nullptr)};
}

// {"instance": the header line, "nfps": [the nfp lines], "ifps": [the ifp lines]}: msum nfp's
// JSON lines as one object.
ApiResponse nfp_request(const json& request) {
  const std::vector<NamedText> texts = read_inputs(request, 1, 1, false);
  OptionReader o(request);
  auto sum = read_sum_options(o);
  const std::optional<int> threads = o.integer("threads");
  const double tolerance = o.number("tolerance").value_or(1e-6);
  const std::string strip_length = o.text("strip-length");
  o.finish();
  if (!sum) return error_response(sum.error());
  if (threads && *threads < 0) return error_response(usage_error("option \"threads\" must not be negative"));
  if (auto e = check_rotation_tolerance(tolerance, "option \"tolerance\"")) return error_response(*e);
  auto instance = parse_nesting_text(texts[0].text, texts[0].name);
  if (!instance) return error_response(instance.error());
  NfpOptions options;
  options.threads = static_cast<unsigned>(threads.value_or(1));  // requests already run side by side
  options.tolerance_degrees = tolerance;
  options.sum = sum.value();
  if (!strip_length.empty()) {
    auto length = parse_strip_length(strip_length, "option \"strip-length\"");
    if (!length) return error_response(length.error());
    options.strip_length = length.value();
  }
  const std::optional<Limits> worker_limits = limits_for_workers();
  if (worker_limits) options.limits = &*worker_limits;
  auto set = no_fit_polygons(instance.value(), options);
  if (!set) return error_response(set.error());
  const NfpSet& s = set.value();
  using ordered = nlohmann::ordered_json;  // the lines' own key order
  ordered out = ordered::object();
  ordered nfps = ordered::array(), ifps = ordered::array();
  std::istringstream lines(write_nfp_lines(s, instance.value(), tolerance));
  for (std::string line; std::getline(lines, line);) {
    ordered object = ordered::parse(line);
    const std::string type = object["type"].get<std::string>();
    if (type == "instance") {
      out["instance"] = std::move(object);
    } else {
      (type == "nfp" ? nfps : ifps).push_back(std::move(object));
    }
  }
  out["nfps"] = std::move(nfps);
  out["ifps"] = std::move(ifps);
  return {200, out.dump() + "\n"};
}

}  // namespace msum::cli::api
