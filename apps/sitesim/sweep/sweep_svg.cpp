#include "sweep_svg.h"
#include "number_format.h"
#include "svg_writer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <vector>

namespace sitesim::cli {
namespace {

constexpr double kPanelW = 420, kPanelH = 320, kMargin = 60, kTop = 50;

std::string num(double v) { return format_fixed(v, 1); }

// A tick label with as many decimals as the tick step needs (never e-notation).
std::string label(double v, double step) {
  const int decimals =
      step >= 1 ? 0 : std::min(6, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  return format_fixed(std::abs(v) < step * 1e-6 ? 0.0 : v, decimals);
}

// The 1-2-5 step that gives about `n` ticks over `span`.
double nice_step(double span, int n) {
  const double raw = span / n, p = std::pow(10.0, std::floor(std::log10(raw))), f = raw / p;
  return (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * p;
}

// A data range widened to whole tick steps, so that points and bars never
// touch the frame and the ticks are round numbers.
struct Range {
  double lo = 0, hi = 1, step = 0.25;
  // Every figure charted is non-negative: the axis never goes below 0;
  // `from_zero` starts it at 0 (exposure and waiting: a bar's height reads
  // as the amount).
  void pad(bool from_zero) {
    if (from_zero) lo = 0;
    if (hi - lo < 1e-9) {
      lo = std::max(0.0, lo - 1);
      hi += 1;
    }
    step = nice_step(hi - lo, 4);
    lo = std::max(0.0, std::floor((lo - 0.04 * (hi - lo)) / step) * step);
    hi = std::ceil((hi + 0.04 * (hi - lo)) / step) * step;
  }
  double map(double v, double a, double b) const { return a + (v - lo) / (hi - lo) * (b - a); }
};

Range range_of(const SweepTable& t, const std::string& metric, bool from_zero) {
  Range r{1e300, -1e300};
  for (const auto& row : t.rows) {
    const auto it = row.stats.find(metric);
    if (it == row.stats.end()) continue;
    r.lo = std::min(r.lo, it->second.lo);
    r.hi = std::max(r.hi, it->second.hi);
  }
  if (r.lo > r.hi) r = {0, 1};
  r.pad(from_zero);
  return r;
}

std::string variant_label(const SweepTable& t, const VariantRow& row) {
  std::string s;
  for (std::size_t i = 0; i < row.values.size(); ++i) {
    const std::string& k = t.keys[i];
    s += (s.empty() ? "" : ", ") + k.substr(k.rfind('.') + 1) + "=" + row.values[i];
  }
  return s;
}

void frame(SvgWriter& o, double x0, const Range& xr, const Range& yr, const std::string& ylabel) {
  const double y0 = kTop, x1 = x0 + kPanelW, y1 = kTop + kPanelH;
  o.element("rect", {o.num("x", x0),
                     o.num("y", y0),
                     o.num("width", kPanelW),
                     o.num("height", kPanelH),
                     {"fill", "none"},
                     {"stroke", "#444"}});
  // Ticks at whole steps (the range is widened to them); counted, not
  // accumulated, so no rounding drift adds or drops one.
  const long nx = std::lround((xr.hi - xr.lo) / xr.step),
             ny = std::lround((yr.hi - yr.lo) / yr.step);
  for (long i = 0; i <= nx; ++i) {
    const double fx = xr.lo + xr.step * static_cast<double>(i);
    o.text({o.num("x", xr.map(fx, x0, x1)), o.num("y", y1 + 16), {"text-anchor", "middle"}},
           label(fx, xr.step));
  }
  for (long i = 0; i <= ny; ++i) {
    const double fy = yr.lo + yr.step * static_cast<double>(i);
    o.text({o.num("x", x0 - 6), o.num("y", yr.map(fy, y1, y0) + 4), {"text-anchor", "end"}},
           label(fy, yr.step));
  }
  o.text({o.num("x", (x0 + x1) / 2), o.num("y", y1 + 36), {"text-anchor", "middle"}},
         "makespan (s)");
  o.text({o.num("x", x0), o.num("y", y0 - 8)}, ylabel);
}

// Text boxes already placed in a panel (11 px sans-serif: about 6.2 px per
// character, 12 px high), so that a point's label goes where it hides no other.
struct Placed {
  std::vector<std::array<double, 4>> boxes;  // x0, y0, x1, y1
  bool free(const std::array<double, 4>& b) const {
    return std::none_of(boxes.begin(), boxes.end(), [&](const auto& o) {
      return b[0] < o[2] && o[0] < b[2] && b[1] < o[3] && o[1] < b[3];
    });
  }
};

// Where the label of the point at (px, py) goes: the first of eight places
// around it that overlaps no label or point placed before; the first place
// when all are taken. Returns the text's anchor (start) and baseline.
std::array<double, 2> place_label(Placed& placed, double px, double py, std::size_t chars,
                                  double x1) {
  const double w = 6.2 * static_cast<double>(chars), h = 12;
  const std::array<std::array<double, 2>, 8> offsets{{{6, -6},
                                                      {6, 14},
                                                      {-6 - w, -6},
                                                      {-6 - w, 14},
                                                      {6, 4},
                                                      {-6 - w, 4},
                                                      {-w / 2, -10},
                                                      {-w / 2, 20}}};
  std::array<double, 2> at{px + offsets[0][0], py + offsets[0][1]};
  for (const auto& d : offsets) {
    const std::array<double, 4> box{px + d[0], py + d[1] - h + 2, px + d[0] + w, py + d[1] + 2};
    if (box[2] > x1 + 40) continue;  // off the panel's right side
    if (placed.free(box)) {
      at = {px + d[0], py + d[1]};
      break;
    }
  }
  placed.boxes.push_back({at[0], at[1] - h + 2, at[0] + w, at[1] + 2});
  return at;
}

void panel(SvgWriter& o, const SweepTable& t, double x0, const std::string& metric,
           const std::string& ylabel) {
  const Range xr = range_of(t, "makespan", false), yr = range_of(t, metric, true);
  frame(o, x0, xr, yr, ylabel);
  const double x1 = x0 + kPanelW, y0 = kTop, y1 = kTop + kPanelH;
  std::vector<std::array<double, 2>> line;
  Placed placed;
  for (const auto& row : t.rows) {  // the points first: no label may hide one
    const auto mx = row.stats.find("makespan"), my = row.stats.find(metric);
    if (mx == row.stats.end() || my == row.stats.end()) continue;
    const double px = xr.map(mx->second.mean, x0, x1), py = yr.map(my->second.mean, y1, y0);
    placed.boxes.push_back({px - 4, py - 4, px + 4, py + 4});
  }
  for (const auto& row : t.rows) {
    const auto mx = row.stats.find("makespan"), my = row.stats.find(metric);
    if (mx == row.stats.end() || my == row.stats.end()) continue;
    const double px = xr.map(mx->second.mean, x0, x1), py = yr.map(my->second.mean, y1, y0);
    line.push_back({px, py});
    o.element("line", {o.num("x1", xr.map(mx->second.lo, x0, x1)),
                       o.num("y1", py),
                       o.num("x2", xr.map(mx->second.hi, x0, x1)),
                       o.num("y2", py),
                       {"stroke", "#888"}});
    o.element("line", {o.num("x1", px),
                       o.num("y1", yr.map(my->second.lo, y1, y0)),
                       o.num("x2", px),
                       o.num("y2", yr.map(my->second.hi, y1, y0)),
                       {"stroke", "#888"}});
    o.element("circle", {o.num("cx", px), o.num("cy", py), {"r", "4"}, {"fill", "#c0392b"}});
    const std::string text = variant_label(t, row);
    const auto at = place_label(placed, px, py, text.size(), x1);
    o.text({o.num("x", at[0]), o.num("y", at[1])}, text);
  }
  if (!line.empty())
    o.element("polyline", {{"points", o.points(line)},
                           {"fill", "none"},
                           {"stroke", "#c0392b"},
                           {"stroke-opacity", "0.4"}});
}

}  // namespace

std::string sweep_svg(const SweepTable& t, const std::string& title) {
  SvgWriter o(num);
  const double width = 2 * kPanelW + 3 * kMargin, height = kTop + kPanelH + 60;
  o.open_svg({o.num("width", width),
              o.num("height", height),
              {"font-family", "sans-serif"},
              {"font-size", "11"}});
  o.element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "white"}});
  o.text({o.num("x", kMargin), {"y", "20"}, {"font-size", "14"}},
         title + " (points: means; bars: 95% CI)");
  panel(o, t, kMargin, "conflicts.exposure", "exposure in conflict (s)");
  panel(o, t, 2 * kMargin + kPanelW, "trips.mean_wait", "mean worker wait per trip (s)");
  o.close("svg");
  return o.str();
}

}  // namespace sitesim::cli
