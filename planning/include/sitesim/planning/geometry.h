#pragma once
/// Small 2-D geometry value types and free functions shared by the planning
/// module and by scenario validation. Lengths are in the scenario's length unit.

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace sitesim::planning {

/// A point or vector in the site plane.
using Vec2 = Eigen::Vector2d;

/// A simple polygon as its vertices in order (either orientation), without a
/// repeated closing vertex.
using Polygon = std::vector<Vec2>;

/// A closed line segment from a to b (a == b is allowed: a point).
struct Segment {
  Vec2 a;
  Vec2 b;
};

/// z-component of the cross product (b - a) x (c - a): > 0 when a, b, c turn left.
double cross(const Vec2& a, const Vec2& b, const Vec2& c);

/// Signed area: positive for counter-clockwise polygons.
double signed_area(const Polygon& poly);

/// The polygon's vertices in counter-clockwise order.
Polygon counter_clockwise(Polygon poly);

/// Distance from p to the closed segment s (works for zero-length segments).
double distance(const Vec2& p, const Segment& s);

/// The point of segment s closest to p.
Vec2 closest_point(const Vec2& p, const Segment& s);

/// Smallest distance between two closed segments (0 when they touch or cross).
double distance(const Segment& s, const Segment& t);

/// True when the closed segments share at least one point (touching counts).
bool intersects(const Segment& s, const Segment& t);

/// Where p lies relative to a polygon.
enum class Side { inside, boundary, outside };

/// Point location; `boundary` when p is within `tol` of an edge.
Side locate(const Vec2& p, const Polygon& poly, double tol = 1e-9);

/// Distance from p to the polygon's boundary (not 0 inside: the boundary distance).
double boundary_distance(const Vec2& p, const Polygon& poly);

/// Smallest distance from segment s to the polygon's boundary.
double boundary_distance(const Segment& s, const Polygon& poly);

/// True when some point of segment s lies strictly inside the polygon
/// (touching the boundary, or running along it, does not count).
bool crosses_interior(const Segment& s, const Polygon& poly);

/// True when every point of segment s lies inside or on the polygon.
bool covered_by(const Segment& s, const Polygon& poly);

/// Why a vertex list is not a simple polygon, or nullopt when it is one:
/// fewer than 3 distinct vertices, zero area, or a self-intersection
/// (the message names the offending edges, 0-based).
std::optional<std::string> simple_polygon_defect(const Polygon& poly);

/// True when `inner` lies inside `outer` (boundaries may touch).
bool within(const Polygon& inner, const Polygon& outer);

/// True when the interiors of two simple polygons overlap (touching does not count).
bool interiors_overlap(const Polygon& a, const Polygon& b);

/// Convex hull, counter-clockwise, collinear points dropped.
Polygon convex_hull(const Polygon& points);

/// The polygon's edges, edge i from vertex i to vertex i+1 (cyclic).
std::vector<Segment> edges(const Polygon& poly);

}  // namespace sitesim::planning
