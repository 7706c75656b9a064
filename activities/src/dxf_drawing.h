#pragma once
// A DXF drawing reduced to what a site layout uses: closed outlines
// (LWPOLYLINE/POLYLINE with bulges), TEXT/MTEXT labels, block definitions and
// their INSERTs, the layer table and $INSUNITS. Read with libdxflib after a
// scan of our own has checked the group structure (dxf_reader.cpp), then
// exploded and flattened into plain polygons (dxf_geometry.cpp).

#include "sitesim/planning/geometry.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sitesim::activities::detail {

using planning::Polygon;
using planning::Vec2;

/// Where an entity is in the DXF file: for messages.
struct DxfRef {
  std::string
      handle;        ///< group code 5 ("" when the file gives none); "INSERT/ENTITY" once exploded
  std::string type;  ///< LWPOLYLINE, POLYLINE, TEXT, MTEXT, INSERT
  int line = 0;      ///< 1-based line of the entity's group code 0
  std::string layer;
  /// `entity 2F (LWPOLYLINE on layer 'walls', line 120)`
  std::string describe() const;
};

struct DxfPolyline {
  DxfRef ref;
  bool closed = false;       ///< flag 1 of group code 70
  bool unsupported = false;  ///< a polyface or mesh (flags 16, 64): not an outline
  bool mirrored = false;     ///< extrusion (0, 0, -1): the object x axis points the other way
  bool tilted = false;       ///< any other extrusion: not in the XY plane
  std::vector<Vec2> points;
  std::vector<double> bulges;  ///< per vertex: the arc to the next vertex
};

struct DxfText {
  DxfRef ref;
  std::string text;  ///< as in the file (MTEXT codes not yet stripped)
  Vec2 at{0.0, 0.0};
  bool mirrored = false;
};

struct DxfInsert {
  DxfRef ref;
  std::string block;
  Vec2 at{0.0, 0.0};
  double sx = 1.0, sy = 1.0;
  double angle_deg = 0.0;
  int cols = 1, rows = 1;
  double col_spacing = 0.0, row_spacing = 0.0;
  bool mirrored = false;
};

/// Entities of model space or of one block definition, in file order.
struct DxfEntities {
  std::vector<DxfPolyline> polylines;
  std::vector<DxfText> texts;
  std::vector<DxfInsert> inserts;
  std::vector<DxfRef> others;  ///< entity kinds a layout does not use (LINE, CIRCLE, HATCH, ...)
  enum class Kind { polyline, text, insert, other };
  std::vector<std::pair<Kind, std::size_t>> order;  ///< all of them in file order
};

struct DxfBlock {
  Vec2 base{0.0, 0.0};
  DxfEntities entities;
};

struct DxfDrawing {
  std::vector<std::string> layers;  ///< the LAYER table, in file order
  DxfEntities model;                ///< model space (paper space is dropped)
  std::map<std::string, DxfBlock> blocks;
  std::optional<int> insunits;  ///< $INSUNITS
};

/// Reads `path`; on failure returns nullopt and sets `error` to a message
/// naming the line (`line 12: ...`) or the whole file.
std::optional<DxfDrawing> read_dxf(const std::string& path, std::string& error);

/// An outline of a listed layer in site coordinates (blocks exploded, arcs
/// flattened, `scale` applied); `defect` says why it cannot be one ("" when it can).
struct DxfShape {
  DxfRef ref;
  std::string
      layer;  ///< the listed layer it counts for (an INSERT's contents count for the INSERT's)
  Polygon outline;
  std::string defect;
};

/// A TEXT or MTEXT of a listed layer: plain text at its insertion point.
struct DxfLabel {
  DxfRef ref;
  std::string layer;
  std::string text;
  Vec2 at{0.0, 0.0};
};

struct DxfContent {
  std::vector<DxfShape> shapes;
  std::vector<DxfLabel> labels;
  std::vector<DxfRef> ignored;  ///< other entities on listed layers (LINE, CIRCLE, ...)
  std::string error;            ///< a limit broken while exploding; nothing else is valid then
};

/// The entities of the listed layers (compared without regard to ASCII case)
/// in model-space order, each INSERT on them exploded in place.
DxfContent explode_dxf(const DxfDrawing& drawing, const std::vector<std::string>& layers,
                       double scale);

/// A TEXT's or MTEXT's plain text: formatting codes (`\P`, `{\fArial;...}`,
/// `%%d`, ...) stripped, `\U+XXXX` decoded, white space runs made one space, trimmed.
std::string dxf_plain_text(const std::string& raw, bool mtext);

/// ASCII upper case: DXF layer names do not distinguish case.
std::string dxf_layer_key(const std::string& name);

/// Arcs (bulges) become chords at most this far from the arc, in site length units.
inline constexpr double kDxfArcTolerance = 0.01;
inline constexpr int kDxfMaxArcChords = 1024;  ///< per arc, whatever the tolerance asks
inline constexpr int kDxfMaxBlockDepth = 16;   ///< INSERTs inside blocks inside ...

/// Limits of what a drawing may hold (docs/scenario-format.md, section 4.1).
inline constexpr std::size_t kMaxDxfBytes = std::size_t{64} << 20;
inline constexpr long kMaxDxfCount =
    1'000'000;  ///< a vertex, knot or control point count in one entity
inline constexpr std::size_t kMaxDxfLine =
    1023;  ///< a value; libdxflib's line buffer holds 1024 bytes

}  // namespace sitesim::activities::detail
