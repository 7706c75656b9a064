#pragma once
// The (s, t) diagram of a worker trip in the style of the paper's Figure 3:
// exact forbidden regions (polygonised ellipses), their bounding boxes dashed,
// the STOP/MOVE plan, the naive walk, axes with ticks and labels, a legend.

#include "sitesim/planning/forbidden_region.h"
#include "sitesim/planning/velocity_plan.h"
#include "svg_writer.h"

#include <algorithm>
#include <cmath>
#include <array>
#include <string>
#include <vector>

namespace sitesim::cli {

/// What the diagram shows; t_end (s) bounds the time axis.
struct SpacetimeFigure {
  const planning::WorkerPath* path = nullptr;
  const std::vector<planning::RegionPiece>* pieces = nullptr;
  const std::vector<planning::RegionComponent>* components = nullptr;
  const planning::VelocityPlan* plan = nullptr;
  const planning::VelocityPlan* naive = nullptr;
  std::vector<std::string> body_names;
  double t_begin = 0.0;
  double t_end = 100.0;
  std::string title;  ///< the first line (scenario, trip, status); none when empty
};

namespace svg_detail {

inline double nice_step(double span) {
  const double raw = span / 8.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10.0 * p;
}

/// Maps (s, t) to SVG pixels (t up).
struct Frame {
  double s_max, t0, t1, w = 640.0, h = 480.0, left = 60.0, top = 44.0;
  double x(double s) const { return left + s / s_max * w; }
  double y(double t) const { return top + h - (std::clamp(t, t0, t1) - t0) / (t1 - t0) * h; }
};

inline void region(SvgWriter& o, const Frame& f, const planning::RegionPiece& p) {
  std::vector<std::array<double, 2>> lo, hi;
  const int n = 48;
  for (int i = 0; i <= n; ++i) {
    const double s = p.box.s_min + (p.box.s_max - p.box.s_min) * i / n;
    if (auto w = p.t_interval(std::clamp(s, p.s0, p.s1))) {
      lo.push_back({f.x(s), f.y(w->lo)});
      hi.push_back({f.x(s), f.y(w->hi)});
    }
  }
  if (lo.empty()) return;
  lo.insert(lo.end(), hi.rbegin(), hi.rend());
  // A reversing zone's region is shaded apart from the body's own (docs/spacetime.md, "Reversing").
  const bool zone = p.part == planning::BodyPart::reversing_zone;
  o.element("polygon", {{"class", zone ? "region zone" : "region"}, {"points", o.points(lo)}});
}

inline void plan_line(SvgWriter& o, const Frame& f, const planning::VelocityPlan& p,
                      const std::string& cls) {
  std::vector<std::array<double, 2>> pts{{f.x(0.0), f.y(p.depart)}};
  for (const auto& seg : p.segments) pts.push_back({f.x(seg.s1), f.y(seg.t1)});
  o.element("polyline", {{"class", cls}, {"points", o.points(pts)}});
}

inline void axes(SvgWriter& o, const Frame& f) {
  o.element("rect", {o.num("x", f.left),
                     o.num("y", f.top),
                     o.num("width", f.w),
                     o.num("height", f.h),
                     {"fill", "none"},
                     {"stroke", "#333"}});
  const double ss = nice_step(f.s_max), ts = nice_step(f.t1 - f.t0);
  for (double s = 0.0; s <= f.s_max + 1e-9; s += ss) {
    o.element("line",
              {o.num("x1", f.x(s)),
               o.num("y1", f.top + f.h),
               o.num("x2", f.x(s)),
               o.num("y2", f.top + f.h + 5),
               {"stroke", "#333"}},
              "");
    o.text({o.num("x", f.x(s)), o.num("y", f.top + f.h + 18), {"text-anchor", "middle"}},
           o.number(s));
  }
  for (double t = std::ceil(f.t0 / ts) * ts; t <= f.t1 + 1e-9; t += ts) {
    o.element("line",
              {o.num("x1", f.left - 5),
               o.num("y1", f.y(t)),
               o.num("x2", f.left),
               o.num("y2", f.y(t)),
               {"stroke", "#333"}},
              "");
    o.text({o.num("x", f.left - 8), o.num("y", f.y(t) + 4), {"text-anchor", "end"}}, o.number(t));
  }
  o.text({o.num("x", f.left + f.w / 2), o.num("y", f.top + f.h + 38), {"text-anchor", "middle"}},
         "s: distance along the path");
  o.text({{"transform", "translate(16," + o.number(f.top + f.h / 2) + ") rotate(-90)"},
          {"text-anchor", "middle"}},
         "t (s)");
}

inline void legend(SvgWriter& o, const Frame& f, bool zones) {
  const double x = f.left + f.w + 15;
  const char* items[][2] = {{"region", "forbidden region (exact)"},
                            {"box", "bounding box (paper)"},
                            {"plan", "STOP/MOVE plan"},
                            {"naive", "naive walk"}};
  if (zones) {
    const double y = f.top + 20 + 22 * 4;
    o.element("rect",
              {{"class", "region zone"},
               o.num("x", x),
               o.num("y", y - 8),
               {"width", "20"},
               {"height", "10"}},
              "");
    o.text({o.num("x", x + 26), o.num("y", y)}, "reversing zone (exact)");
  }
  for (int i = 0; i < 4; ++i) {
    const double y = f.top + 20 + 22 * i;
    if (i == 0) {
      o.element("rect",
                {{"class", "region"},
                 o.num("x", x),
                 o.num("y", y - 8),
                 {"width", "20"},
                 {"height", "10"}},
                "");
    } else {
      o.element("line",
                {{"class", items[i][0]},
                 o.num("x1", x),
                 o.num("y1", y - 3),
                 o.num("x2", x + 20),
                 o.num("y2", y - 3)},
                "");
    }
    o.text({o.num("x", x + 26), o.num("y", y)}, items[i][1]);
  }
}

}  // namespace svg_detail

/// The SVG document. Regions, boxes and plans are clipped to the plot area
/// (a region of a body that stays put runs on past t_end).
inline std::string spacetime_svg(const SpacetimeFigure& fig) {
  using namespace svg_detail;
  Frame f{std::max(fig.path->length(), 1e-9), fig.t_begin, fig.t_end};
  const bool zones = std::any_of(
      fig.pieces->begin(), fig.pieces->end(),
      [](const planning::RegionPiece& p) { return p.part == planning::BodyPart::reversing_zone; });
  SvgWriter o;
  o.open_svg(
      {{"width", "900"}, {"height", "580"}, {"font-family", "sans-serif"}, {"font-size", "11"}});
  o.style(
      ".region{fill:#d62728;fill-opacity:0.45;stroke:#d62728}"
      ".box{fill:none;stroke:#555;stroke-dasharray:4 "
      "3}.plan{fill:none;stroke:#2ca02c;stroke-width:2.5}"
      ".naive{fill:none;stroke:#1f77b4;stroke-dasharray:6 4;stroke-width:1.5}" +
      std::string(
          zones ? ".region.zone{fill:#ff7f0e;fill-opacity:0.3;stroke:#ff7f0e;stroke-dasharray:3 2}"
                : ""));
  o.open("defs", {}, "").open("clipPath", {{"id", "plot"}}, "");
  o.element("rect",
            {o.num("x", f.left), o.num("y", f.top), o.num("width", f.w), o.num("height", f.h)}, "");
  o.close("clipPath", "").close("defs");
  o.element("rect", {{"width", "900"}, {"height", "580"}, {"fill", "white"}});
  if (!fig.title.empty())
    o.text({{"id", "title"},
            o.num("x", f.left),
            {"y", "24"},
            {"font-size", "15"},
            {"font-weight", "bold"}},
           fig.title);
  o.open("g", {{"clip-path", "url(#plot)"}});
  for (const auto& p : *fig.pieces) region(o, f, p);
  for (const auto& c : *fig.components) {
    o.element("rect", {{"class", "box"},
                       o.num("x", f.x(c.box.s_min)),
                       o.num("y", f.y(c.box.t_max)),
                       o.num("width", f.x(c.box.s_max) - f.x(c.box.s_min)),
                       o.num("height", f.y(c.box.t_min) - f.y(c.box.t_max))});
    o.text({o.num("x", f.x(c.box.s_max) + 3), o.num("y", f.y(c.box.t_max) + 10)},
           fig.body_names[c.body]);
  }
  plan_line(o, f, *fig.naive, "naive");
  plan_line(o, f, *fig.plan, "plan");
  o.close("g");
  axes(o, f);
  legend(o, f, zones);
  o.close("svg");
  return o.str();
}

}  // namespace sitesim::cli
