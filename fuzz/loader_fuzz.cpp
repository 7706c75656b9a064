// libFuzzer target: arbitrary bytes as scenario text into the loader
// (docs/fuzzing.md). The loader must never crash, hang, leak or throw; its
// answer must be consistent (a scenario exactly when there is no error, every
// diagnostic well formed), and a scenario it accepts must satisfy the format's
// documented rules (docs/scenario-format.md section 14.2), re-checked here.
#include "sitesim/activities/loader.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

using sitesim::activities::Diagnostic;
using sitesim::activities::Distribution;
using sitesim::activities::LoadResult;
using sitesim::activities::Scenario;
using sitesim::planning::Polygon;
using sitesim::planning::Vec2;

const char* const kFile = "fuzz.yaml";

[[noreturn]] void violated(const char* what, const std::string& detail = "") {
  std::fprintf(stderr, "loader_fuzz: invariant violated: %s %s\n", what, detail.c_str());
  std::abort();
}
void require(bool ok, const char* what, const std::string& detail = "") {
  if (!ok) violated(what, detail);
}

// The format's number rule: finite and at most 1e12 in magnitude.
bool in_range(double v) { return std::isfinite(v) && std::fabs(v) <= 1e12; }
bool in_range(const Vec2& p) { return in_range(p.x()) && in_range(p.y()); }
bool points_in_range(const std::vector<Vec2>& ps) {
  for (const Vec2& p : ps)
    if (!in_range(p)) return false;
  return true;
}
bool positive(double v) { return in_range(v) && v > 0.0; }
bool non_negative(double v) { return in_range(v) && v >= 0.0; }

// A message must be the loader's own words, never an exception's (a marker
// that the input itself holds may be quoted back).
void check_diagnostic(const Diagnostic& d, const std::string& input) {
  const std::string text = d.to_string();
  require(d.file == kFile, "diagnostic names another file:", text);
  require(d.line >= 0 && d.column >= 0, "negative position:", text);
  require(!d.message.empty(), "empty message:", text);
  for (const char* marker : {"bad_alloc", "std::", "json.exception", "stod", "terminate called"})
    require(text.find(marker) == std::string::npos || input.find(marker) != std::string::npos,
            "internal message leaked:", text);
}

// Strict UTF-8 (no overlong forms, no surrogates, at most U+10FFFF): what the
// JSON and HTML writers need of every text the loader accepts, whether it was
// written as raw bytes or as a YAML escape ("\xff", "\ud800").
bool valid_utf8(const std::string& text) {
  const auto* p = reinterpret_cast<const unsigned char*>(text.data());
  const auto* end = p + text.size();
  while (p < end) {
    const unsigned c = *p++;
    if (c < 0x80) continue;
    int more = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : -1;
    if (more < 0 || c > 0xF4 || end - p < more) return false;
    unsigned cp = c & (0x3Fu >> more);
    for (int i = 0; i < more; ++i, ++p) {
      if ((*p & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (*p & 0x3Fu);
    }
    const unsigned least[] = {0, 0x80, 0x800, 0x10000};
    if (cp < least[more] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
  }
  return true;
}

void check_texts(const Scenario& sc) {
  std::vector<const std::string*> texts{&sc.name, &sc.description, &sc.length_unit};
  for (const auto& p : sc.site.points) texts.push_back(&p.name);
  for (const auto& o : sc.site.obstacles) texts.push_back(&o.id);
  for (const auto& e : sc.equipment) texts.push_back(&e.id);
  for (const auto& r : sc.resources) texts.push_back(&r.id);
  for (const auto& f : sc.fleets) texts.push_back(&f.id);
  for (const auto& w : sc.workers) texts.push_back(&w.id);
  for (const auto& a : sc.activities) texts.push_back(&a.id);
  for (const auto& x : sc.expect) texts.push_back(&x.metric);
  for (const std::string* t : texts) require(valid_utf8(*t), "a text is not valid UTF-8:", *t);
}

void check_distribution(const Distribution& d) {
  require(in_range(d.a) && in_range(d.b) && in_range(d.c), "distribution parameter out of range");
  require(std::isfinite(d.mean()), "distribution mean not finite");
}

void check_site(const Scenario& sc) {
  const auto& site = sc.site;
  require(site.boundary.size() >= 3 && points_in_range(site.boundary), "boundary");
  require(!sitesim::planning::simple_polygon_defect(site.boundary), "boundary not simple");
  for (const auto& p : site.points) require(in_range(p.xy), "named point out of range", p.name);
  for (const auto& o : site.obstacles) {
    require(points_in_range(o.polygon) && !sitesim::planning::simple_polygon_defect(o.polygon),
            "obstacle not a simple polygon:", o.id);
    require(sitesim::planning::within(o.polygon, site.boundary),
            "obstacle outside the site:", o.id);
  }
}

// A body is a disk (radius > 0) or an oriented box (positive length and width,
// radius 0): exactly one (docs/scenario-format.md, box footprints).
template <class Body>
bool one_shape(const Body& b) {
  if (b.footprint)
    return b.radius == 0.0 && positive(b.footprint->length) && positive(b.footprint->width);
  return positive(b.radius);
}

void check_bodies(const Scenario& sc) {
  for (const auto& e : sc.equipment) {
    require(one_shape(e) && positive(e.speed), "equipment shape/speed:", e.id);
    require(e.route.size() >= 2 && points_in_range(e.route), "equipment route:", e.id);
    require(non_negative(e.dwell) && in_range(e.start), "equipment dwell/start:", e.id);
    require(!e.until || (in_range(*e.until) && *e.until > e.start), "equipment until:", e.id);
  }
  for (const auto& r : sc.resources) require(r.capacity > 0, "resource capacity:", r.id);
  for (const auto& f : sc.fleets) {
    require(f.count >= 1 && f.count <= 100000, "fleet count:", f.id);
    require(one_shape(f) && positive(f.speed) && in_range(f.start_at), "fleet shape/speed:", f.id);
    require(!f.cycle.empty(), "fleet cycle empty:", f.id);
    for (const auto& step : f.cycle) {
      check_distribution(step.duration);
      require(points_in_range(step.route), "fleet route:", f.id);
    }
  }
}

void check_trip(const sitesim::activities::Trip& t) {
  require(t.path.empty() ? (t.from && t.to) : t.path.size() >= 2, "trip needs from/to or a path");
  require(points_in_range(t.path) && (!t.from || in_range(*t.from)) && (!t.to || in_range(*t.to)),
          "trip point out of range");
  require(in_range(t.depart) && in_range(t.start), "trip depart/start");
  require(!t.every || positive(*t.every), "trip every");
  require(!t.until || (in_range(*t.until) && *t.until > t.start), "trip until");
}

void check_people_and_work(const Scenario& sc) {
  for (const auto& w : sc.workers) {
    require(positive(w.radius) && positive(w.speed), "worker radius/speed:", w.id);
    for (const auto& t : w.trips) check_trip(t);
  }
  for (const auto& a : sc.activities) {
    require(a.duration.has_value() != a.work.has_value(),
            "activity needs one of duration/work:", a.id);
    if (a.duration) check_distribution(*a.duration);
    if (a.work) require(a.work->cycles > 0 && sc.fleet(a.work->fleet), "activity work:", a.id);
    for (const auto& p : a.after)
      require(non_negative(p.lag) && sc.activity(p.id), "activity after:", a.id);
    for (const auto& t : a.trips) {
      require(sc.worker(t.worker) != nullptr, "activity trip worker:", a.id);
      check_trip(t.trip);
    }
  }
}

void check_config(const Scenario& sc) {
  const auto& p = sc.planning;
  require(positive(p.sample_spacing) && non_negative(p.margin) && non_negative(p.safety_buffer),
          "planning spacing/margin/buffer");
  require(p.alternatives >= 1 && p.alternatives <= 100, "planning alternatives");
  require(sc.run.replications >= 1 && sc.run.replications <= 100000, "run replications");
  require(positive(sc.run.horizon), "run horizon");
}

void check_scenario(const Scenario& sc) {
  require(sc.version == 1 || sc.version == 2, "version");  // the format versions the loader accepts
  check_texts(sc);
  check_site(sc);
  check_bodies(sc);
  check_people_and_work(sc);
  check_config(sc);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  LoadResult r;
  try {
    r = sitesim::activities::load_scenario_text(text, kFile);
  } catch (const std::exception& e) {
    violated("the loader threw:", e.what());
  }
  bool errors = false;
  for (const Diagnostic& d : r.diagnostics) {
    check_diagnostic(d, text);
    errors = errors || d.severity == Diagnostic::Severity::error;
  }
  require(errors != r.scenario.has_value(), "a scenario must come exactly when there is no error");
  if (r.scenario) check_scenario(*r.scenario);
  return 0;
}
