// Reading a DXF file into a DxfDrawing. libdxflib trusts its input (a vertex
// count of 2e9 is allocated as given, a number that does not parse is read as
// whatever the stream left), so the file is split into groups here, each
// group checked, and only then handed to libdxflib one group at a time; that
// also gives every entity its line number for messages.
#include "dxf_drawing.h"
#include "input_file.h"
#include "number_text.h"

#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sitesim::activities::detail {

std::string DxfRef::describe() const {
  std::string out =
      "entity " + (handle.empty() ? std::string("without handle") : handle) + " (" + type;
  if (!layer.empty()) out += " on layer '" + layer + "'";
  if (line > 0) out += ", line " + std::to_string(line);
  return out + ")";
}

namespace {

/// The entity being read by the scan, handed to the callbacks when it completes.
struct EntityInfo {
  DxfRef ref;
  bool paper_space = false;
  double ext[3] = {0.0, 0.0, 1.0};
  bool mirrored() const { return ext[2] < 0.0 && ext[0] == 0.0 && ext[1] == 0.0; }
  bool tilted() const { return !(ext[0] == 0.0 && ext[1] == 0.0 && ext[2] != 0.0); }
};

class Collector : public DL_CreationAdapter {
 public:
  explicit Collector(DxfDrawing& out) : out_(out), current_(&out.model) {}
  EntityInfo done;  ///< the entity whose callbacks libdxflib is about to make

  void addLayer(const DL_LayerData& d) override { out_.layers.push_back(d.name); }
  void addBlock(const DL_BlockData& d) override {
    close_polyline();
    const bool paper = d.name.rfind("*Paper_Space", 0) == 0 || d.name.rfind("*PAPER_SPACE", 0) == 0;
    DxfBlock& b = paper ? scratch_ : out_.blocks[d.name];
    b = DxfBlock{{d.bpx, d.bpy}, {}};
    current_ = &b.entities;
  }
  void endBlock() override {
    close_polyline();
    current_ = &out_.model;
  }
  void addPolyline(const DL_PolylineData& d) override {
    close_polyline();
    if (done.paper_space) return;
    DxfPolyline p;
    p.ref = done.ref;
    p.closed = (d.flags & 1) != 0;
    p.unsupported = (d.flags & (16 | 64)) != 0;
    p.mirrored = done.mirrored();
    p.tilted = done.tilted();
    current_->order.emplace_back(DxfEntities::Kind::polyline, current_->polylines.size());
    current_->polylines.push_back(std::move(p));
    open_ = &current_->polylines.back();
  }
  void addVertex(const DL_VertexData& d) override {
    if (!open_) return;  // a VERTEX outside a POLYLINE, or of paper space
    open_->points.push_back({d.x, d.y});
    open_->bulges.push_back(d.bulge);
  }
  void addMTextChunk(const std::string& text) override { chunks_ += text; }
  void addMText(const DL_MTextData& d) override { text(chunks_ + d.text, d.ipx, d.ipy); }
  void addText(const DL_TextData& d) override { text(d.text, d.ipx, d.ipy); }
  void addInsert(const DL_InsertData& d) override {
    if (done.paper_space) return;
    DxfInsert i;
    i.ref = done.ref;
    i.block = d.name;
    i.at = {d.ipx, d.ipy};
    i.sx = d.sx;
    i.sy = d.sy;
    i.angle_deg = d.angle;
    i.cols = d.cols;
    i.rows = d.rows;
    i.col_spacing = d.colSp;
    i.row_spacing = d.rowSp;
    i.mirrored = done.mirrored();
    current_->order.emplace_back(DxfEntities::Kind::insert, current_->inserts.size());
    current_->inserts.push_back(std::move(i));
  }
  void setVariableInt(const std::string& key, int value, int) override {
    if (key == "$INSUNITS") out_.insunits = value;
  }
  /// Called by the scan at every entity boundary.
  void entity_done(bool keeps_polyline) {
    if (!keeps_polyline) close_polyline();
    chunks_.clear();
  }
  void other_entity() {
    if (done.paper_space) return;
    current_->order.emplace_back(DxfEntities::Kind::other, current_->others.size());
    current_->others.push_back(done.ref);
  }
  void close_polyline() { open_ = nullptr; }

 private:
  void text(const std::string& t, double x, double y) {
    if (done.paper_space) return;
    current_->order.emplace_back(DxfEntities::Kind::text, current_->texts.size());
    current_->texts.push_back({done.ref, t, {x, y}, done.mirrored()});
  }
  DxfDrawing& out_;
  DxfEntities* current_;
  DxfPolyline* open_ = nullptr;  ///< the POLYLINE whose VERTEX entities follow
  DxfBlock scratch_;             ///< paper-space blocks land here and are dropped
  std::string chunks_;
};

bool is_real_code(int c) {
  return (c >= 10 && c <= 59) || (c >= 110 && c <= 149) || (c >= 210 && c <= 239) ||
         (c >= 460 && c <= 469) || (c >= 1010 && c <= 1059);
}

// The count codes libdxflib allocates arrays for, by entity type.
bool is_count(const std::string& type, int code) {
  return (type == "LWPOLYLINE" && code == 90) || (type == "SPLINE" && (code >= 72 && code <= 74)) ||
         (type == "LEADER" && code == 76);
}

std::string strip(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
  std::size_t i = 0;
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  return s.substr(i);
}

bool has_binary(const std::string& s) {
  for (unsigned char c : s)
    if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7F) return true;
  return false;
}

std::optional<double> parse_real(std::string s) {
  for (char& c : s)
    if (c == ',') c = '.';  // as libdxflib: some writers use a decimal comma
  return finite_number(s);
}

/// Splits the text into groups, checks each, feeds libdxflib.
class Scan {
 public:
  Scan(std::istream& in, DL_Dxf& dxf, Collector& c) : in_(in), dxf_(dxf), c_(c) {}
  /// One checked group to libdxflib, through its own reader: its handlers
  /// read the group from members that only that reader sets.
  void feed(int code, const std::string& value) {
    one_.clear();
    one_.str(std::to_string(code) + "\n" + value + "\n");
    dxf_.readDxfGroups(one_, &c_);
  }
  /// "" when the file was read to its EOF group, else the error.
  std::string run();

 private:
  bool next_line(std::string& s);
  std::string check(int code, const std::string& value);
  void track(int code, const std::string& value);
  void feed_entity_start(const std::string& value);
  std::string at(int line) const { return "line " + std::to_string(line) + ": "; }
  std::string in_entity() const {
    return cur_.ref.type.empty() ? "" : " (in " + cur_.ref.describe() + ")";
  }
  std::istream& in_;
  DL_Dxf& dxf_;
  Collector& c_;
  int line_ = 0;
  std::string section_;
  bool expect_section_name_ = false;
  EntityInfo cur_;
  std::istringstream one_;
};

bool Scan::next_line(std::string& s) {
  if (!std::getline(in_, s)) return false;
  ++line_;
  return true;
}

std::string Scan::run() {
  std::string code_text, value;
  while (next_line(code_text)) {
    const int code_line = line_;
    if (has_binary(code_text))
      return at(code_line) + "binary data where a group code should be (not an ASCII DXF file)";
    const std::string ct = strip(code_text);
    int code = -1;
    auto [p, ec] = std::from_chars(ct.data(), ct.data() + ct.size(), code);
    if (ec != std::errc() || p != ct.data() + ct.size() || code < 0 || code > 1071)
      return at(code_line) + "expected a group code (a whole number 0 to 1071), found '" +
             (ct.size() > 20 ? ct.substr(0, 17) + "..." : ct) + "'";
    if (!next_line(value))
      return at(code_line) + "the file ends after group code " + ct +
             " without its value (truncated?)";
    if (value.size() > kMaxDxfLine)
      return at(line_) + "a value longer than " + std::to_string(kMaxDxfLine) + " characters" +
             in_entity();
    if (has_binary(value))
      return at(line_) + "binary data in a value (not an ASCII DXF file)" + in_entity();
    value = strip(value);
    if (std::string e = check(code, value); !e.empty()) return at(line_) + e + in_entity();
    if (code == 999) continue;  // a comment; libdxflib parses "dxflib ..." ones unchecked
    if (code == 0) {
      const bool eof = value == "EOF";
      feed_entity_start(value);
      cur_.ref.line = code_line;
      if (eof) return {};
    } else {
      track(code, value);
      feed(code, value);
    }
  }
  return "the file ends at line " + std::to_string(line_) +
         " without its closing '0 / EOF' group (truncated?)";
}

std::string Scan::check(int code, const std::string& value) {
  if (is_real_code(code) && !parse_real(value))
    return "expected a finite number for group code " + std::to_string(code) + ", found '" +
           (value.size() > 20 ? value.substr(0, 17) + "..." : value) + "'";
  if (is_count(cur_.ref.type, code)) {
    long n = 0;
    auto [p, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
    if (ec != std::errc() || p != value.data() + value.size() || n < 0 || n > kMaxDxfCount)
      return "count '" + value + "' (group code " + std::to_string(code) +
             ") is not a whole number from 0 to " + std::to_string(kMaxDxfCount);
  }
  return {};
}

void Scan::track(int code, const std::string& value) {
  if (expect_section_name_ && code == 2) section_ = value;
  expect_section_name_ = false;
  if (code == 5) cur_.ref.handle = value.size() > 16 ? value.substr(0, 16) : value;
  if (code == 8) cur_.ref.layer = value;
  if (code == 67) cur_.paper_space = value == "1";
  if (code >= 210 && code <= 230 && code % 10 == 0)
    cur_.ext[(code - 210) / 10] = *parse_real(value);
}

// A code 0 completes the previous entity: libdxflib makes its callbacks now.
void Scan::feed_entity_start(const std::string& value) {
  const std::string& done = cur_.ref.type;
  const bool drawing = section_ == "ENTITIES" || section_ == "BLOCKS";
  c_.done = cur_;
  c_.entity_done(done == "POLYLINE" || done == "VERTEX");
  feed(0, value);
  if (done == "LWPOLYLINE") c_.close_polyline();
  static const char* const used[] = {"LWPOLYLINE", "POLYLINE", "VERTEX", "SEQEND", "TEXT",
                                     "MTEXT",      "INSERT",   "ATTRIB", "ATTDEF", "BLOCK",
                                     "ENDBLK",     "SECTION",  "ENDSEC", "EOF"};
  if (drawing && !done.empty() &&
      std::find(std::begin(used), std::end(used), done) == std::end(used))
    c_.other_entity();
  expect_section_name_ = value == "SECTION";
  if (value == "ENDSEC") section_.clear();
  cur_ = EntityInfo{};
  cur_.ref.type = value.size() > 32 ? value.substr(0, 32) : value;
}

}  // namespace

std::optional<DxfDrawing> read_dxf(const std::string& path, std::string& error) {
  std::ifstream in;
  if (!open_input_file(path, kMaxDxfBytes, in, error)) return std::nullopt;
  char head[22] = {};
  in.read(head, sizeof head);
  if (std::string(head, static_cast<std::size_t>(in.gcount())).rfind("AutoCAD Binary DXF", 0) ==
      0) {
    error = "a binary DXF file; save the drawing as ASCII DXF";
    return std::nullopt;
  }
  in.clear();
  in.seekg(0);
  DxfDrawing out;
  Collector collector(out);
  DL_Dxf dxf;
  std::istringstream empty;
  dxf.in(empty, &collector);  // initialises the reader's state; reads nothing
  try {
    error = Scan(in, dxf, collector).run();
  } catch (
      const std::exception&) {  // a defect of the library's own parsing the scan did not foresee
    error = "the DXF library could not read the file (a malformed group it does not expect)";
  }
  if (!error.empty()) return std::nullopt;
  return out;
}

}  // namespace sitesim::activities::detail
