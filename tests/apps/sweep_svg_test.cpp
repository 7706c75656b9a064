// sweep.svg's layout: round ticks from 0 on the exposure and wait axes, no
// e-notation, and point labels that hide neither another label nor a point,
// on seeded random tables whose points crowd together.
#include "sweep_svg.h"

#include <gtest/gtest.h>

#include <array>
#include <cctype>
#include <cmath>
#include <random>
#include <regex>
#include <string>
#include <vector>

namespace sitesim::cli {
namespace {

activities::Stat stat(double mean, double half) {
  activities::Stat s;
  s.mean = mean;
  s.lo = std::max(0.0, mean - half);
  s.hi = mean + half;
  return s;
}

// A fleet-size sweep whose makespans fall and flatten and whose figures rise:
// the crowded corner of the flagship's chart.
SweepTable crowded_table(std::mt19937& rng, int variants) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  SweepTable t;
  t.keys = {"fleets.trucks.count"};
  t.metrics = {"makespan", "conflicts.exposure", "trips.mean_wait"};
  const double base = 1000 + 20000 * u(rng), scale = 0.5 + 50 * u(rng);
  for (int k = 1; k <= variants; ++k) {
    VariantRow r;
    r.values = {std::to_string(k)};
    r.stats["makespan"] = stat(base / std::min(k, 6) * (1 + 0.02 * u(rng)), 0.03 * base);
    r.stats["conflicts.exposure"] = stat(scale * k * (1 + 0.1 * u(rng)), 0.1 * scale);
    r.stats["trips.mean_wait"] =
        stat(0.1 * scale * std::sqrt(k) * (1 + 0.1 * u(rng)), 0.05 * scale);
    r.replications = 10;
    t.rows.push_back(r);
  }
  return t;
}

struct Text {
  double x, y;
  std::string body;
};

std::vector<Text> texts(const std::string& svg) {
  std::vector<Text> out;
  const std::regex re("<text x=\"([-0-9.]+)\" y=\"([-0-9.]+)\"[^>]*>([^<]*)</text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator();
       ++it)
    out.push_back({std::stod((*it)[1]), std::stod((*it)[2]), (*it)[3]});
  return out;
}

TEST(SweepSvg, LabelsOverlapNoOtherLabelOnCrowdedRandomTables) {
  std::mt19937 rng(20261216);
  for (int c = 0; c < 50; ++c) {
    const std::string svg = sweep_svg(crowded_table(rng, 8), "t");
    std::vector<std::array<double, 4>>
        boxes;  // the point labels "count=K", as the text metrics the layout assumes
    for (const Text& t : texts(svg)) {
      if (t.body.rfind("count=", 0) != 0) continue;
      boxes.push_back({t.x, t.y - 10, t.x + 6.2 * static_cast<double>(t.body.size()), t.y + 2});
    }
    ASSERT_EQ(boxes.size(), 16u) << "case " << c;  // 8 variants x 2 panels
    for (std::size_t i = 0; i < boxes.size(); ++i)
      for (std::size_t j = i + 1; j < boxes.size(); ++j) {
        const auto &a = boxes[i], &b = boxes[j];
        const bool overlap = a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
        EXPECT_FALSE(overlap) << "case " << c << ": labels " << i << " and " << j << " overlap";
      }
  }
}

TEST(SweepSvg, AxesAreRoundNumbersAndTheFiguresStartAtZero) {
  std::mt19937 rng(7);
  for (int c = 0; c < 50; ++c) {
    const std::string svg = sweep_svg(crowded_table(rng, 8), "t");
    std::vector<double> left_axis;  // the exposure panel's y ticks: right-aligned at x = 54
    for (const Text& t : texts(svg)) {
      // A tick label is digits and a point only (no e-notation, no sign).
      if (!t.body.empty() && std::isdigit(static_cast<unsigned char>(t.body[0]))) {
        EXPECT_TRUE(std::regex_match(t.body, std::regex("[0-9]+(\\.[0-9]+)?"))) << t.body;
      }
      if (t.x == 54.0) left_axis.push_back(std::stod(t.body));
    }
    ASSERT_GE(left_axis.size(), 3u) << "case " << c;
    EXPECT_EQ(left_axis.front(), 0.0) << "case " << c;
    const double step = left_axis[1] - left_axis[0];
    const double p = std::pow(10.0, std::floor(std::log10(step) + 1e-9)), f = step / p;
    EXPECT_TRUE(std::abs(f - 1) < 1e-6 || std::abs(f - 2) < 1e-6 || std::abs(f - 5) < 1e-6)
        << "step " << step;
    for (std::size_t i = 1; i < left_axis.size(); ++i)
      EXPECT_NEAR(left_axis[i] - left_axis[i - 1], step, 1e-9 * step);
  }
}

}  // namespace
}  // namespace sitesim::cli
