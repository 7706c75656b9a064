#include "sweep_svg.h"
#include "xml_text.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace sitesim::cli {
namespace {

constexpr double kPanelW = 420, kPanelH = 320, kMargin = 60, kTop = 50;

std::string num(double v) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(1) << v;
  return o.str();
}

std::string label(double v) {
  std::ostringstream o;
  if (std::abs(v) >= 100) o << std::fixed << std::setprecision(0) << v;  // 10050, not 1.005e+04
  else o << std::setprecision(4) << v;
  return o.str();
}


// A data range padded so that points and bars never touch the frame.
struct Range {
  double lo = 0, hi = 1;
  // Every figure charted is non-negative: the padding never takes the axis below 0.
  void pad() {
    if (hi - lo < 1e-9) { lo -= 1; hi += 1; }
    const double p = 0.08 * (hi - lo);
    lo = lo >= 0.0 ? std::max(0.0, lo - p) : lo - p;
    hi += p;
  }
  double map(double v, double a, double b) const { return a + (v - lo) / (hi - lo) * (b - a); }
};

Range range_of(const SweepTable& t, const std::string& metric) {
  Range r{1e300, -1e300};
  for (const auto& row : t.rows) {
    const auto it = row.stats.find(metric);
    if (it == row.stats.end()) continue;
    r.lo = std::min(r.lo, it->second.lo);
    r.hi = std::max(r.hi, it->second.hi);
  }
  if (r.lo > r.hi) r = {0, 1};
  r.pad();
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

void frame(std::ostringstream& o, double x0, const Range& xr, const Range& yr, const std::string& ylabel) {
  const double y0 = kTop, x1 = x0 + kPanelW, y1 = kTop + kPanelH;
  o << "<rect x=\"" << num(x0) << "\" y=\"" << num(y0) << "\" width=\"" << num(kPanelW) << "\" height=\""
    << num(kPanelH) << "\" fill=\"none\" stroke=\"#444\"/>\n";
  for (int i = 0; i <= 4; ++i) {
    const double fx = xr.lo + (xr.hi - xr.lo) * i / 4.0, fy = yr.lo + (yr.hi - yr.lo) * i / 4.0;
    o << "<text x=\"" << num(xr.map(fx, x0, x1)) << "\" y=\"" << num(y1 + 16) << "\" text-anchor=\"middle\">"
      << label(fx) << "</text>\n";
    o << "<text x=\"" << num(x0 - 6) << "\" y=\"" << num(yr.map(fy, y1, y0) + 4) << "\" text-anchor=\"end\">"
      << label(fy) << "</text>\n";
  }
  o << "<text x=\"" << num((x0 + x1) / 2) << "\" y=\"" << num(y1 + 36) << "\" text-anchor=\"middle\">makespan (s)</text>\n";
  o << "<text x=\"" << num(x0) << "\" y=\"" << num(y0 - 8) << "\">" << xml_escape(ylabel) << "</text>\n";
}

void panel(std::ostringstream& o, const SweepTable& t, double x0, const std::string& metric, const std::string& ylabel) {
  const Range xr = range_of(t, "makespan"), yr = range_of(t, metric);
  frame(o, x0, xr, yr, ylabel);
  const double x1 = x0 + kPanelW, y0 = kTop, y1 = kTop + kPanelH;
  std::string line;
  for (const auto& row : t.rows) {
    const auto mx = row.stats.find("makespan"), my = row.stats.find(metric);
    if (mx == row.stats.end() || my == row.stats.end()) continue;
    const double px = xr.map(mx->second.mean, x0, x1), py = yr.map(my->second.mean, y1, y0);
    line += num(px) + "," + num(py) + " ";
    o << "<line x1=\"" << num(xr.map(mx->second.lo, x0, x1)) << "\" y1=\"" << num(py) << "\" x2=\""
      << num(xr.map(mx->second.hi, x0, x1)) << "\" y2=\"" << num(py) << "\" stroke=\"#888\"/>\n";
    o << "<line x1=\"" << num(px) << "\" y1=\"" << num(yr.map(my->second.lo, y1, y0)) << "\" x2=\"" << num(px)
      << "\" y2=\"" << num(yr.map(my->second.hi, y1, y0)) << "\" stroke=\"#888\"/>\n";
    o << "<circle cx=\"" << num(px) << "\" cy=\"" << num(py) << "\" r=\"4\" fill=\"#c0392b\"/>\n";
    o << "<text x=\"" << num(px + 6) << "\" y=\"" << num(py - 6) << "\">" << xml_escape(variant_label(t, row)) << "</text>\n";
  }
  if (!line.empty())
    o << "<polyline points=\"" << line << "\" fill=\"none\" stroke=\"#c0392b\" stroke-opacity=\"0.4\"/>\n";
}

}  // namespace

std::string sweep_svg(const SweepTable& t, const std::string& title) {
  std::ostringstream o;
  const double width = 2 * kPanelW + 3 * kMargin, height = kTop + kPanelH + 60;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\"" << num(height)
    << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << num(kMargin) << "\" y=\"20\" font-size=\"14\">" << xml_escape(title)
    << " (points: means; bars: 95% CI)</text>\n";
  panel(o, t, kMargin, "conflicts.exposure", "exposure in conflict (s)");
  panel(o, t, 2 * kMargin + kPanelW, "trips.mean_wait", "mean worker wait per trip (s)");
  o << "</svg>\n";
  return o.str();
}

}  // namespace sitesim::cli
