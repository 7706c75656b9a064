#include "roadmap_obstacle_index.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

namespace sitesim::planning::detail {
namespace {

struct Cut {
  double u;  ///< parameter along the cut segment
  Vec2 p;    ///< the point (on the wall)
};

BBox box_of(const Polygon& poly) {
  BBox b(BPoint(poly[0].x(), poly[0].y()), BPoint(poly[0].x(), poly[0].y()));
  for (const Vec2& p : poly) bg::expand(b, BPoint(p.x(), p.y()));
  return b;
}

// Parameters u in (0, 1) where s meets wall e: a proper crossing, or an
// endpoint of e lying on s (covers touches and collinear overlaps).
// The cut's point is put on the wall itself (projected, or the wall's vertex),
// so that a clipped edge ends on the boundary, not a rounding error outside it.
void add_cuts(const Segment& s, const Segment& e, std::vector<Cut>& cuts) {
  if (!intersects(s, e)) return;
  const Vec2 d = s.b - s.a;
  const Vec2 f = e.b - e.a;
  const double denom = d.x() * f.y() - d.y() * f.x();
  const Vec2 w = e.a - s.a;
  if (denom != 0.0) {
    const double u = (w.x() * f.y() - w.y() * f.x()) / denom;
    if (u > 0.0 && u < 1.0) cuts.push_back({u, closest_point(s.a + u * d, e)});
  }
  const double len2 = d.squaredNorm();
  if (len2 == 0.0) return;
  for (const Vec2& q : {e.a, e.b}) {
    const double u = (q - s.a).dot(d) / len2;
    if (u > 0.0 && u < 1.0 && distance(q, s) <= 1e-12 * (1.0 + std::sqrt(len2)))
      cuts.push_back({u, q});
  }
}

std::vector<Cut> sorted_cuts(const Segment& s, std::vector<Cut> cuts) {
  cuts.push_back({0.0, s.a});
  cuts.push_back({1.0, s.b});
  std::sort(cuts.begin(), cuts.end(), [](const Cut& x, const Cut& y) { return x.u < y.u; });
  return cuts;
}

}  // namespace

BBox box_of(const Segment& s, double pad) {
  return BBox(BPoint(std::min(s.a.x(), s.b.x()) - pad, std::min(s.a.y(), s.b.y()) - pad),
              BPoint(std::max(s.a.x(), s.b.x()) + pad, std::max(s.a.y(), s.b.y()) + pad));
}

ObstacleIndex::ObstacleIndex(Polygon boundary, std::vector<Polygon> obstacles)
    : boundary_(std::move(boundary)), obstacles_(std::move(obstacles)) {
  std::vector<BoxId> wall_boxes;
  std::vector<BoxId> obstacle_boxes;
  auto add_walls = [&](const Polygon& poly, int owner) {
    for (const Segment& e : edges(poly)) {
      wall_boxes.emplace_back(box_of(e), static_cast<unsigned>(walls_.size()));
      walls_.push_back({e, owner});
    }
  };
  add_walls(boundary_, -1);
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    add_walls(obstacles_[i], static_cast<int>(i));
    obstacle_boxes.emplace_back(box_of(obstacles_[i]), static_cast<unsigned>(i));
  }
  // Packing (bulk-loading) constructors: better trees than one-by-one inserts.
  wall_tree_ = BoxTree(wall_boxes.begin(), wall_boxes.end());
  obstacle_tree_ = BoxTree(obstacle_boxes.begin(), obstacle_boxes.end());
}

std::vector<unsigned> ObstacleIndex::walls_near(const BBox& box) const {
  std::vector<BoxId> hits;
  wall_tree_.query(bgi::intersects(box), std::back_inserter(hits));
  std::vector<unsigned> out;
  out.reserve(hits.size());
  for (const BoxId& h : hits) out.push_back(h.second);
  std::sort(out.begin(), out.end());
  return out;
}

double ObstacleIndex::clearance(const Segment& s) const {
  if (walls_.empty()) return std::numeric_limits<double>::infinity();
  std::vector<BoxId> nearest;
  wall_tree_.query(bgi::nearest(BPoint(s.a.x(), s.a.y()), 1), std::back_inserter(nearest));
  const double upper = distance(s, walls_[nearest.front().second].seg);
  double best = upper;
  for (unsigned w : walls_near(box_of(s, upper))) best = std::min(best, distance(s, walls_[w].seg));
  return best;
}

bool ObstacleIndex::inside_obstacle(const Vec2& p, int except) const {
  std::vector<BoxId> hits;
  obstacle_tree_.query(bgi::intersects(BPoint(p.x(), p.y())), std::back_inserter(hits));
  return std::any_of(hits.begin(), hits.end(), [&](const BoxId& h) {
    return static_cast<int>(h.second) != except && locate(p, obstacles_[h.second]) == Side::inside;
  });
}

bool ObstacleIndex::is_free(const Vec2& p) const {
  return locate(p, boundary_) != Side::outside && !inside_obstacle(p);
}

bool ObstacleIndex::is_free(const Segment& s) const {
  if (!is_free(s.a) || !is_free(s.b)) return false;
  std::vector<int> touched;
  std::vector<Cut> boundary_cuts;
  for (unsigned w : walls_near(box_of(s))) {
    if (!intersects(s, walls_[w].seg)) continue;
    if (walls_[w].owner < 0) {
      add_cuts(s, walls_[w].seg, boundary_cuts);
    } else {
      touched.push_back(walls_[w].owner);
    }
  }
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
  for (int o : touched) {
    if (crosses_interior(s, obstacles_[static_cast<std::size_t>(o)])) return false;
  }
  // s touches the boundary: it stays inside when every piece between touches does.
  const std::vector<Cut> cuts = sorted_cuts(s, std::move(boundary_cuts));
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (cuts[i + 1].u - cuts[i].u <= 1e-12) continue;
    if (locate(0.5 * (cuts[i].p + cuts[i + 1].p), boundary_) == Side::outside) return false;
  }
  return true;
}

std::vector<Segment> ObstacleIndex::clip_to_site(const Segment& s) const {
  std::vector<Cut> raw;
  for (unsigned w : walls_near(box_of(s))) {
    if (walls_[w].owner < 0) add_cuts(s, walls_[w].seg, raw);
  }
  const std::vector<Cut> cuts = sorted_cuts(s, std::move(raw));
  std::vector<Segment> out;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (cuts[i + 1].u - cuts[i].u <= 1e-12) continue;
    const Vec2& a = cuts[i].p;
    const Vec2& b = cuts[i + 1].p;
    if (locate(0.5 * (a + b), boundary_) == Side::outside) continue;
    if (!out.empty() && out.back().b == a) {
      out.back().b = b;  // consecutive inside pieces (a touch in between) stay one
    } else {
      out.push_back({a, b});
    }
  }
  return out;
}

}  // namespace sitesim::planning::detail
