// Exploding INSERTs and flattening bulges: a drawing's entities on the listed
// layers as polygons and labels in site coordinates.
#include "dxf_drawing.h"

#include <algorithm>
#include <cmath>

namespace sitesim::activities::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// p -> (a x + b y + tx, c x + d y + ty)
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, tx = 0, ty = 0;
  Vec2 operator()(const Vec2& p) const {
    return {a * p.x() + b * p.y() + tx, c * p.x() + d * p.y() + ty};
  }
  Affine then(const Affine& o) const {  // o after this
    return {o.a * a + o.b * c, o.a * b + o.b * d,          o.c * a + o.d * c,
            o.c * b + o.d * d, o.a * tx + o.b * ty + o.tx, o.c * tx + o.d * ty + o.ty};
  }
  double stretch() const {  // the largest singular value: how much a length can grow
    const double s = a * a + b * b + c * c + d * d, det = a * d - b * c;
    return std::sqrt((s + std::sqrt(std::max(0.0, s * s - 4.0 * det * det))) / 2.0);
  }
};

const Affine kMirror{-1, 0, 0, 1, 0, 0};  // object coordinates with extrusion (0, 0, -1)

Affine insert_copy(const DxfInsert& ins, const Vec2& base, int col, int row) {
  const double rad = ins.angle_deg * kPi / 180.0;
  const double cs = std::cos(rad), sn = std::sin(rad);
  // block point -> minus base -> scaled -> array offset -> rotated -> at the insertion point
  const double ox = col * ins.col_spacing, oy = row * ins.row_spacing;
  const double px = -base.x() * ins.sx + ox, py = -base.y() * ins.sy + oy;
  Affine t{cs * ins.sx,
           -sn * ins.sy,
           sn * ins.sx,
           cs * ins.sy,
           cs * px - sn * py + ins.at.x(),
           sn * px + cs * py + ins.at.y()};
  return ins.mirrored ? t.then(kMirror) : t;
}

// The points of the arc from p to q of bulge b (excluding p, including q), in object coordinates.
void arc_points(const Vec2& p, const Vec2& q, double bulge, double tol, std::vector<Vec2>& out) {
  const Vec2 v = q - p;
  const double chord = v.norm();
  if (bulge == 0.0 || chord == 0.0) {
    out.push_back(q);
    return;
  }
  const double theta = 4.0 * std::atan(bulge);  // signed included angle, counter-clockwise positive
  const Vec2 centre = (p + q) / 2.0 + Vec2(-v.y(), v.x()) * ((1.0 - bulge * bulge) / (4.0 * bulge));
  const double r = (p - centre).norm();
  const double step = tol < r ? 2.0 * std::acos(1.0 - tol / r) : kPi;
  const int n =
      std::clamp(static_cast<int>(std::ceil(std::abs(theta) / step)), 1, kDxfMaxArcChords);
  const double a0 = std::atan2(p.y() - centre.y(), p.x() - centre.x());
  for (int k = 1; k < n; ++k) {
    const double a = a0 + theta * k / n;
    out.push_back(centre + r * Vec2(std::cos(a), std::sin(a)));
  }
  out.push_back(q);
}

class Exploder {
 public:
  Exploder(const DxfDrawing& d, const std::vector<std::string>& layers, double scale)
      : d_(d), layers_(layers), scale_{scale, 0, 0, scale, 0, 0} {}
  DxfContent run();

 private:
  bool listed(const std::string& layer) const {
    return std::find(layers_.begin(), layers_.end(), dxf_layer_key(layer)) != layers_.end();
  }
  void entities(const DxfEntities& e, const Affine& t, const std::string* layer,
                const std::string& prefix, int depth);
  void polyline(const DxfPolyline& p, const Affine& t, const std::string& layer,
                const std::string& prefix);
  void insert(const DxfInsert& ins, const Affine& t, const std::string& layer,
              const std::string& prefix, int depth);
  bool spend(std::size_t n, const DxfRef& ref);
  static DxfRef renamed(DxfRef r, const std::string& prefix) {
    r.handle = prefix + r.handle;
    return r;
  }
  const DxfDrawing& d_;
  const std::vector<std::string>& layers_;
  Affine scale_;
  DxfContent out_;
  std::size_t budget_ = static_cast<std::size_t>(kMaxDxfCount);
};

bool Exploder::spend(std::size_t n, const DxfRef& ref) {
  if (!out_.error.empty()) return false;
  if (n <= budget_) {
    budget_ -= n;
    return true;
  }
  out_.error = ref.describe() + ": the listed layers explode into more than " +
               std::to_string(kMaxDxfCount) + " vertices, labels and block copies";
  return false;
}

DxfContent Exploder::run() {
  entities(d_.model, scale_, nullptr, "", 0);
  if (!out_.error.empty()) return DxfContent{{}, {}, {}, out_.error};
  return std::move(out_);
}

// `layer` is the INSERT's layer inside a block (its contents count for it), else null.
void Exploder::entities(const DxfEntities& e, const Affine& t, const std::string* layer,
                        const std::string& prefix, int depth) {
  const auto counts = [&](const DxfRef& r) {
    return layer ? *layer : (listed(r.layer) ? r.layer : std::string());
  };
  for (const auto& [kind, k] : e.order) {
    if (!out_.error.empty()) return;
    switch (kind) {
      case DxfEntities::Kind::polyline:
        if (const std::string l = counts(e.polylines[k].ref); !l.empty())
          polyline(e.polylines[k], t, l, prefix);
        break;
      case DxfEntities::Kind::text: {
        const DxfText& x = e.texts[k];
        const std::string l = counts(x.ref);
        if (l.empty() || !spend(1, x.ref)) break;
        const Affine tt = x.mirrored ? kMirror.then(t) : t;
        out_.labels.push_back(
            {renamed(x.ref, prefix), l, dxf_plain_text(x.text, x.ref.type == "MTEXT"), tt(x.at)});
        break;
      }
      case DxfEntities::Kind::insert:
        if (const std::string l = counts(e.inserts[k].ref); !l.empty())
          insert(e.inserts[k], t, l, prefix, depth);
        break;
      case DxfEntities::Kind::other:
        if (const std::string l = counts(e.others[k]); !l.empty() && spend(1, e.others[k]))
          out_.ignored.push_back(renamed(e.others[k], prefix));
        break;
    }
  }
}

void Exploder::polyline(const DxfPolyline& drawn, const Affine& t, const std::string& layer,
                        const std::string& prefix) {
  DxfPolyline p = drawn;
  if (!p.closed && p.points.size() >= 4 && p.points.front() == p.points.back()) {
    p.closed = true;  // closed by repeating its first vertex
    p.points.pop_back();
    p.bulges.pop_back();
  }
  DxfShape s{renamed(p.ref, prefix), layer, {}, {}};
  if (p.unsupported)
    s.defect = "is a polyface or polygon mesh, not an outline";
  else if (p.tilted)
    s.defect = "does not lie in the XY plane (extrusion direction other than (0, 0, 1))";
  if (!s.defect.empty() || !spend(p.points.size(), p.ref)) {
    if (!s.defect.empty()) out_.shapes.push_back(std::move(s));
    return;
  }
  const Affine tt = p.mirrored ? kMirror.then(t) : t;
  const double tol = kDxfArcTolerance / std::max(tt.stretch(), 1e-300);
  std::vector<Vec2> local;
  const std::size_t n = p.points.size();
  if (n > 0) local.push_back(p.points[0]);
  for (std::size_t i = 0; i + 1 < n || (p.closed && i < n && n > 1); ++i) {
    const Vec2& q = p.points[(i + 1) % n];
    arc_points(p.points[i], q, p.bulges[i], tol, local);
    if (i + 1 == n) local.pop_back();  // the closing arc ends at the first point
  }
  if (!spend(local.size(), p.ref)) return;
  for (const Vec2& v : local) s.outline.push_back(tt(v));
  if (!p.closed) s.defect = "is an open polyline (an outline must be closed)";
  out_.shapes.push_back(std::move(s));
}

void Exploder::insert(const DxfInsert& ins, const Affine& t, const std::string& layer,
                      const std::string& prefix, int depth) {
  const auto it = d_.blocks.find(ins.block);
  if (it == d_.blocks.end()) {
    out_.ignored.push_back(renamed(ins.ref, prefix));  // the file's own defect; nothing to draw
    return;
  }
  if (depth >= kDxfMaxBlockDepth) {
    if (out_.error.empty())
      out_.error = ins.ref.describe() + ": blocks nest more than " +
                   std::to_string(kDxfMaxBlockDepth) + " levels deep (block '" + ins.block +
                   "' inserts itself?)";
    return;
  }
  const int cols = std::max(ins.cols, 1), rows = std::max(ins.rows, 1);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      if (!spend(1, ins.ref)) return;
      const std::string name =
          prefix + ins.ref.handle +
          (cols * 1LL * rows > 1 ? "[" + std::to_string(r * cols + c) + "]" : "") + "/";
      entities(it->second.entities, insert_copy(ins, it->second.base, c, r).then(t), &layer, name,
               depth + 1);
    }
  }
}

}  // namespace

DxfContent explode_dxf(const DxfDrawing& drawing, const std::vector<std::string>& layers,
                       double scale) {
  std::vector<std::string> keys;
  for (const auto& l : layers) keys.push_back(dxf_layer_key(l));
  return Exploder(drawing, keys, scale).run();
}

}  // namespace sitesim::activities::detail
