// SPDX-License-Identifier: Apache-2.0
// SVG picture of a sum: inputs, their convex pieces, the sum (even-odd fill), its arrangement and tight set;
// for a plan also the robot's placements, the path and the start's free-space component.
#include <algorithm>
#include <cstdio>

#include "msum/io.hpp"

namespace msum {

namespace {

constexpr double kContentPx = 800;  // the longer side of the drawing, in pixels
constexpr double kMarginPx = 20;
constexpr double kMinWidthPx = 460;  // room for the legend
constexpr double kLineHeightPx = 20;

/// Bounding box of everything drawn, in model units (doubles are enough for a picture).
struct Box {
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
  bool empty = true;
  void add(const RatPoint& p) {
    if (empty) {
      min_x = max_x = p.fx();
      min_y = max_y = p.fy();
      empty = false;
      return;
    }
    min_x = std::min(min_x, p.fx());
    max_x = std::max(max_x, p.fx());
    min_y = std::min(min_y, p.fy());
    max_y = std::max(max_y, p.fy());
  }
  void add(const RatRing& ring) {
    for (const RatPoint& p : ring) add(p);
  }
  void add(const std::vector<RatPolygonWithHoles>& polygons) {
    for (const RatPolygonWithHoles& p : polygons) add(p.outer);  // holes lie inside
  }
};

/// Model -> pixel map: uniform scale, y flipped so that up is up, legend band on top.
class Frame {
 public:
  Frame(const Box& box, double legend_px) : box_(box) {
    double extent = std::max(box.max_x - box.min_x, box.max_y - box.min_y);
    scale_ = extent > 0 ? kContentPx / extent : 1;
    top_ = kMarginPx + legend_px;
    width_ = std::max((box.max_x - box.min_x) * scale_ + 2 * kMarginPx, kMinWidthPx);
    height_ = (box.max_y - box.min_y) * scale_ + top_ + kMarginPx;
  }
  std::string point(const RatPoint& p) const {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.2f %.2f", kMarginPx + (p.fx() - box_.min_x) * scale_,
                  top_ + (box_.max_y - p.fy()) * scale_);
    return buf;
  }
  double width() const { return width_; }
  double height() const { return height_; }

 private:
  Box box_;
  double scale_ = 1, top_ = 0, width_ = 0, height_ = 0;
};

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

void append_ring_path(std::string& d, const Frame& f, const RatRing& ring) {
  for (std::size_t i = 0; i < ring.size(); ++i) {
    d += i == 0 ? "M " : " L ";
    d += f.point(ring[i]);
  }
  d += " Z ";
}

std::string polygons_path(const Frame& f, const std::vector<RatPolygonWithHoles>& polygons) {
  std::string d;
  for (const RatPolygonWithHoles& p : polygons) {
    append_ring_path(d, f, p.outer);
    for (const RatRing& h : p.holes) append_ring_path(d, f, h);
  }
  return d;
}

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::size_t vertex_count(const std::vector<RatPolygonWithHoles>& polygons) {
  std::size_t n = 0;
  for (const RatPolygonWithHoles& p : polygons) {
    n += p.outer.size();
    for (const RatRing& h : p.holes) n += h.size();
  }
  return n;
}

std::size_t hole_count(const std::vector<RatPolygonWithHoles>& polygons) {
  std::size_t n = 0;
  for (const RatPolygonWithHoles& p : polygons) n += p.holes.size();
  return n;
}

std::string describe_set(const std::vector<RatPolygonWithHoles>& polygons) {
  return plural(polygons.size(), "polygon", "polygons") + ", " +
         plural(vertex_count(polygons), "vertex", "vertices") + ", " + plural(hole_count(polygons), "hole", "holes");
}

struct Layer {
  const char* id;
  const char* style;
};

constexpr Layer kSum{"sum", R"(fill="#9ecae1" fill-opacity="0.85" stroke="#08519c" stroke-width="1.5")"};
constexpr Layer kArrangement{"arrangement", R"(fill="none" stroke="#525252" stroke-width="0.4" stroke-opacity="0.7")"};
constexpr Layer kP{"p", R"(fill="#fc9272" fill-opacity="0.25" stroke="#cb181d" stroke-width="1.5")"};
constexpr Layer kQ{"q", R"(fill="#a1d99b" fill-opacity="0.3" stroke="#238b45" stroke-width="1.5")"};
constexpr Layer kPiecesP{"pieces-p",
                         R"(fill="none" stroke="#cb181d" stroke-width="0.6" stroke-opacity="0.6" stroke-dasharray="3 2")"};
constexpr Layer kPiecesQ{"pieces-q",
                         R"(fill="none" stroke="#238b45" stroke-width="0.6" stroke-opacity="0.6" stroke-dasharray="3 2")"};

constexpr Layer kFreeRegion{"free-region", R"(fill="#fee391" fill-opacity="0.7" stroke="#cc4c02" stroke-width="1")"};
constexpr Layer kPlacements{"placements", R"(fill="#a1d99b" fill-opacity="0.5" stroke="#238b45" stroke-width="1")"};

constexpr const char* kTightColour = "#d94801";
constexpr const char* kPathColour = "#6a51a3";
constexpr const char* kFreeColour = "#cc4c02";
constexpr double kTightDotRadiusPx = 3;

void append_layer(std::string& out, const Layer& layer, const std::string& d) {
  if (d.empty()) return;
  out += "<path id=\"" + std::string(layer.id) + "\" " + layer.style + " fill-rule=\"evenodd\" d=\"" + d + "\"/>\n";
}

std::string pieces_path(const Frame& f, const std::vector<ConvexPiece>& pieces) {
  std::string d;
  for (const ConvexPiece& piece : pieces) append_ring_path(d, f, piece);
  return d;
}

std::string edges_path(const Frame& f, const std::vector<std::pair<RatPoint, RatPoint>>& edges) {
  std::string d;
  for (const auto& [a, b] : edges) d += "M " + f.point(a) + " L " + f.point(b) + " ";
  return d;
}

void append_dot(std::string& out, const Frame& f, const RatPoint& p, double radius, const char* attributes) {
  std::string xy = f.point(p);
  std::size_t space = xy.find(' ');
  out += "<circle cx=\"" + xy.substr(0, space) + "\" cy=\"" + xy.substr(space + 1) + "\" r=\"" + number(radius) + "\" " +
         attributes + "/>\n";
}

/// Tight segments as thick lines and tight points as dots, over everything else.
void append_tight(std::string& out, const Frame& f, const TightSet& tight) {
  if (tight.empty()) return;
  out += "<g id=\"tight\" fill=\"" + std::string(kTightColour) + "\" stroke=\"" + kTightColour +
         "\" stroke-width=\"3\" stroke-linecap=\"round\">\n";
  for (const auto& [a, b] : tight.segments) out += "<path d=\"M " + f.point(a) + " L " + f.point(b) + "\"/>\n";
  for (const RatPoint& p : tight.points) append_dot(out, f, p, kTightDotRadiusPx, "stroke=\"none\"");
  out += "</g>\n";
}

/// The path as a polyline with its start and goal marked.
void append_path(std::string& out, const Frame& f, const std::vector<RatPoint>& path, const std::vector<RatPoint>& markers) {
  if (path.size() >= 2) {
    std::string d;
    for (std::size_t i = 0; i < path.size(); ++i) d += (i == 0 ? "M " : " L ") + f.point(path[i]);
    out += "<path id=\"path\" fill=\"none\" stroke=\"" + std::string(kPathColour) +
           "\" stroke-width=\"2.5\" stroke-linejoin=\"round\" d=\"" + d + "\"/>\n";
  }
  if (markers.empty()) return;
  out += "<g id=\"markers\">\n";
  for (const RatPoint& p : markers) {
    append_dot(out, f, p, 5, ("fill=\"white\" stroke=\"" + std::string(kPathColour) + "\" stroke-width=\"2\"").c_str());
  }
  out += "</g>\n";
}

/// Zero-width parts of the free region: thin lines and small dots.
void append_free_degenerate(std::string& out, const Frame& f, const PointsAndSegments& parts) {
  if (parts.empty()) return;
  out += "<g id=\"free-degenerate\" stroke=\"" + std::string(kFreeColour) + "\" stroke-width=\"2\">\n";
  for (const auto& [a, b] : parts.segments) out += "<path d=\"M " + f.point(a) + " L " + f.point(b) + "\"/>\n";
  for (const RatPoint& p : parts.points) append_dot(out, f, p, 2.5, ("fill=\"" + std::string(kFreeColour) + "\" stroke=\"none\"").c_str());
  out += "</g>\n";
}

std::vector<std::pair<std::string, const char*>> legend_lines(const SvgScene& s) {
  std::vector<std::pair<std::string, const char*>> lines;  // text, colour of its swatch
  auto with_pieces = [](std::string text, std::size_t pieces) {
    return pieces == 0 ? text : text + "; " + plural(pieces, "convex piece", "convex pieces");
  };
  if (!s.p.empty() || !s.pieces_p.empty()) lines.emplace_back(with_pieces(s.p_name + ": " + describe_set(s.p), s.pieces_p.size()), "#cb181d");
  if (!s.q.empty() || !s.pieces_q.empty()) lines.emplace_back(with_pieces(s.q_name + ": " + describe_set(s.q), s.pieces_q.size()), "#238b45");
  if (!s.sum.empty()) lines.emplace_back(s.sum_name + ": " + describe_set(s.sum), "#08519c");
  if (!s.arrangement_edges.empty()) lines.emplace_back("arrangement: " + plural(s.arrangement_edges.size(), "edge", "edges"), "#525252");
  if (!s.tight.empty()) {
    lines.emplace_back("tight set: " + plural(s.tight.points.size(), "point", "points") + ", " +
                           plural(s.tight.segments.size(), "segment", "segments"),
                       kTightColour);
  }
  if (!s.placements.empty()) lines.emplace_back("robot at the start and at the goal", "#238b45");
  if (s.path.size() >= 2) lines.emplace_back("path: " + plural(s.path.size() - 1, "segment", "segments"), kPathColour);
  if (!s.free_region.empty() || !s.free_degenerate.empty() || s.free_region_unbounded) {
    std::string text = "free space reachable from the start: " + describe_set(s.free_region);
    if (s.free_region_unbounded) text += ", and all around the obstacles";
    lines.emplace_back(text, kFreeColour);
  }
  return lines;
}

void append_legend(std::string& out, const std::vector<std::pair<std::string, const char*>>& lines) {
  out += "<g id=\"legend\" font-family=\"sans-serif\" font-size=\"14\" fill=\"#252525\">\n";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    double y = kMarginPx + kLineHeightPx * static_cast<double>(i);
    out += "<rect x=\"" + number(kMarginPx) + "\" y=\"" + number(y) + "\" width=\"12\" height=\"12\" fill=\"" +
           lines[i].second + "\"/>";
    out += "<text x=\"" + number(kMarginPx + 18) + "\" y=\"" + number(y + 11) + "\">" + lines[i].first + "</text>\n";
  }
  out += "</g>\n";
}

}  // namespace

std::string write_svg(const SvgScene& scene) {
  Box box;
  box.add(scene.p);
  box.add(scene.q);
  box.add(scene.sum);
  for (const ConvexPiece& piece : scene.pieces_p) box.add(piece);
  for (const ConvexPiece& piece : scene.pieces_q) box.add(piece);
  for (const auto& [a, b] : scene.arrangement_edges) {
    box.add(a);
    box.add(b);
  }
  box.add(scene.placements);
  box.add(scene.free_region);
  for (const RatPoint& p : scene.path) box.add(p);
  for (const RatPoint& p : scene.markers) box.add(p);
  for (const RatPoint& p : scene.tight.points) box.add(p);
  for (const auto& [a, b] : scene.tight.segments) {
    box.add(a);
    box.add(b);
  }
  auto lines = legend_lines(scene);
  Frame f(box, kLineHeightPx * static_cast<double>(lines.size()) + 8);

  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + number(f.width()) + "\" height=\"" +
         number(f.height()) + "\" viewBox=\"0 0 " + number(f.width()) + " " + number(f.height()) + "\">\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  append_layer(out, kFreeRegion, polygons_path(f, scene.free_region));
  append_layer(out, kSum, polygons_path(f, scene.sum));
  append_layer(out, kArrangement, edges_path(f, scene.arrangement_edges));
  append_layer(out, kP, polygons_path(f, scene.p));
  append_layer(out, kQ, polygons_path(f, scene.q));
  append_layer(out, kPiecesP, pieces_path(f, scene.pieces_p));
  append_layer(out, kPiecesQ, pieces_path(f, scene.pieces_q));
  append_layer(out, kPlacements, polygons_path(f, scene.placements));
  append_free_degenerate(out, f, scene.free_degenerate);
  append_tight(out, f, scene.tight);
  append_path(out, f, scene.path, scene.markers);
  append_legend(out, lines);
  out += "</svg>\n";
  return out;
}

}  // namespace msum
