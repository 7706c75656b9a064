// Replay parts of report.html's data: the embedded trips (with their (s, t)
// regions), body motion in the replay windows, conflicts, per-worker waiting,
// the conflict histogram, and the figures of how all of it was thinned.
#include "report_data.h"
#include "report_st.h"
#include "report_thin.h"

#include <algorithm>
#include <map>

namespace sitesim::cli::report {
namespace {

using activities::ConflictRecord;
using activities::ReplicationResult;
using activities::TripRecord;
using nlohmann::ordered_json;

double trip_end(const TripRecord& t) { return std::max({t.depart, t.arrive, t.naive_arrive}); }

std::vector<Window> trip_windows(const ReplicationResult& rep,
                                 const std::vector<std::size_t>& chosen, double pad) {
  std::vector<Window> ws;
  for (std::size_t i : chosen) {
    const TripRecord& t = rep.trips[i];
    ws.push_back({std::max(0.0, t.depart - pad), trip_end(t) + pad});
  }
  // Without trips, replay the first hour so the equipment can still be watched.
  if (ws.empty()) ws.push_back({0.0, std::min(std::max(rep.makespan, 1.0), 3600.0)});
  return merge_windows(std::move(ws));
}

ordered_json regions_json(const activities::Scenario& sc, const ReplicationResult& rep,
                          const TripRecord& t, const ReportOptions& opt) {
  const activities::Worker* w = sc.worker(t.worker);
  StQuery q;
  q.worker_radius = w ? w->radius : 0.5;
  q.worker_speed = w ? w->speed : 1.0;
  q.safety_buffer = sc.planning.safety_buffer;
  q.t_min = t.depart;
  q.t_max = trip_end(t) + 0.25 * (trip_end(t) - t.depart) + 10.0;
  q.max_pieces = opt.max_region_pieces;
  q.samples = opt.region_samples;
  ordered_json out = ordered_json::array();
  for (const RegionOutline& r : trip_region_outlines(t.path, rep.bodies, q)) {
    ordered_json st = ordered_json::array();  // flat [s, t, s, t, ...]: a month of pieces adds up
    for (const auto& v : r.st) {
      st.push_back(quantize(v[0]));
      st.push_back(quantize(v[1]));
    }
    out.push_back({{"body", r.body}, {"st", st}});
  }
  return {{"t_max", quantize(q.t_max)}, {"speed", q.worker_speed}, {"pieces", out}};
}

// The executed plan's knots (trajectories.csv) as a flat [t, x, y, ...] array.
ordered_json trajectory_json(const ReplicationResult& rep, std::size_t i) {
  ordered_json flat = ordered_json::array();
  if (i >= rep.trajectories.size()) return flat;
  for (const auto& k : rep.trajectories[i].knots) {
    flat.push_back(quantize(k.t));
    flat.push_back(quantize(k.p.x()));
    flat.push_back(quantize(k.p.y()));
  }
  return flat;
}

ordered_json trip_json(const activities::Scenario& sc, const ReplicationResult& rep, std::size_t i,
                       const ReportOptions& opt) {
  const TripRecord& t = rep.trips[i];
  ordered_json plan = ordered_json::array();
  for (const auto& p : t.plan)
    plan.push_back({p.action == planning::PlanAction::stop ? 1 : 0, quantize(p.t0), quantize(p.t1),
                    quantize(p.s0), quantize(p.s1)});
  return {{"index", t.index},
          {"worker", t.worker},
          {"source", t.source},
          {"activity", t.activity},
          {"epoch", t.epoch},
          {"depart", quantize(t.depart)},
          {"arrive", quantize(t.arrive)},
          {"naive_arrive", quantize(t.naive_arrive)},
          {"status", activities::to_string(t.status)},
          {"reason", t.reason},
          {"length", quantize(t.length)},
          {"wait", quantize(t.wait)},
          {"naive_conflicts", t.naive_conflicts},
          {"residual_conflicts", t.residual_conflicts},
          {"exposure", quantize(t.exposure)},
          {"min_clearance", quantize(t.min_clearance)},
          {"alternatives", t.alternatives},
          {"path", points_json(t.path)},
          {"plan", plan},
          {"trajectory", trajectory_json(rep, i)},
          {"st", t.path.size() >= 2 ? regions_json(sc, rep, t, opt) : ordered_json()}};
}

// Bodies as flat [t, x, y, t, x, y, ...] arrays over the replay windows.
ordered_json bodies_json(const activities::Scenario& sc, const ReplicationResult& rep,
                         const std::vector<Window>& windows, double tol, std::size_t& knots_in,
                         std::size_t& knots_out) {
  ordered_json out = ordered_json::array();
  for (const auto& b : rep.bodies) {
    const bool scripted = std::any_of(sc.equipment.begin(), sc.equipment.end(),
                                      [&](const activities::Equipment& e) { return e.id == b.id; });
    const auto ks = replay_knots(b.trajectory, windows, tol);
    knots_in += b.trajectory.knots.size();
    knots_out += ks.size();
    ordered_json flat = ordered_json::array();
    for (const auto& k : ks) {
      flat.push_back(quantize(k.t));
      flat.push_back(quantize(k.p.x()));
      flat.push_back(quantize(k.p.y()));
    }
    out.push_back({{"id", b.id},
                   {"radius", b.radius},
                   {"kind", scripted ? "equipment" : "fleet"},
                   {"knots", flat}});
    // A box body: drawn as its rectangle turned to its heading (docs/report.md).
    if (b.box) out.back()["footprint"] = {b.box->length, b.box->width};
    // Driven backwards: the spans [t0, t1] of reversed travel (it faces away
    // from its motion) and the zone drawn behind it then (docs/report.md).
    if (b.box) {
      ordered_json spans = ordered_json::array();
      for (std::size_t i = 0; i + 1 < ks.size(); ++i) {
        if (!ks[i].reverse || !(ks[i + 1].t > ks[i].t) || ks[i + 1].p == ks[i].p) continue;
        if (!spans.empty() && spans.back().get<double>() == quantize(ks[i].t))
          spans.back() = quantize(ks[i + 1].t);
        else
          spans.push_back(quantize(ks[i].t)), spans.push_back(quantize(ks[i + 1].t));
      }
      if (!spans.empty()) {
        out.back()["reversing"] = spans;
        if (b.reversing_zone > 0.0) out.back()["reversing_zone"] = b.reversing_zone;
      }
    }
  }
  return out;
}

// Conflict markers [trip, body, residual, begin, end, min_separation, x, y]:
// those of embedded trips first, then the others in record order, up to the cap.
ordered_json conflicts_json(const ReplicationResult& rep, const std::vector<char>& embedded_trip,
                            std::size_t cap) {
  std::map<std::string, int> body_index;
  for (std::size_t i = 0; i < rep.bodies.size(); ++i)
    body_index.emplace(rep.bodies[i].id, static_cast<int>(i));
  std::vector<const ConflictRecord*> order;
  for (int pass = 0; pass < 2; ++pass)
    for (const auto& c : rep.conflicts) {
      const auto ti = static_cast<std::size_t>(c.trip);
      const bool emb = ti < embedded_trip.size() && embedded_trip[ti];
      if (emb == (pass == 0) && order.size() < cap) order.push_back(&c);
    }
  std::sort(order.begin(), order.end(), [](const ConflictRecord* a, const ConflictRecord* b) {
    return std::tie(a->begin, a->trip, a->body) < std::tie(b->begin, b->trip, b->body);
  });
  ordered_json out = ordered_json::array();
  for (const ConflictRecord* c : order) {
    auto it = body_index.find(c->body);
    out.push_back({c->trip, it == body_index.end() ? -1 : it->second, c->residual ? 1 : 0,
                   quantize(c->begin), quantize(c->end), quantize(c->min_separation),
                   quantize(c->at.x()), quantize(c->at.y())});
  }
  return out;
}

ordered_json workers_json(const activities::Scenario& sc, const ReplicationResult& rep) {
  ordered_json out = ordered_json::array();
  for (const auto& w : sc.workers) {
    double wait = 0.0;
    std::int64_t trips = 0, unreachable = 0, naive = 0, residual = 0;
    for (const auto& t : rep.trips) {
      if (t.worker != w.id) continue;
      ++trips;
      wait += t.wait;
      unreachable += t.status == planning::PlanStatus::unreachable ? 1 : 0;
      naive += t.naive_conflicts;
      residual += t.residual_conflicts;
    }
    out.push_back({{"id", w.id},
                   {"radius", w.radius},
                   {"speed", w.speed},
                   {"trips", trips},
                   {"total_wait", quantize(wait)},
                   {"mean_wait", quantize(trips ? wait / static_cast<double>(trips) : 0.0)},
                   {"unreachable", unreachable},
                   {"naive_conflicts", naive},
                   {"residual_conflicts", residual}});
  }
  return out;
}

// Conflicts over time from every record (not only the embedded ones).
ordered_json histogram_json(const ReplicationResult& rep, int bins) {
  double span = std::max(rep.makespan, 1.0);
  for (const auto& c : rep.conflicts) span = std::max(span, c.begin);
  const double width = span / bins;
  std::vector<std::int64_t> naive(static_cast<std::size_t>(bins), 0), residual = naive;
  for (const auto& c : rep.conflicts) {
    const auto b =
        static_cast<std::size_t>(std::clamp(static_cast<int>(c.begin / width), 0, bins - 1));
    ++(c.residual ? residual : naive)[b];
  }
  return {{"bin_width", quantize(width, 3)}, {"naive", naive}, {"residual", residual}};
}

}  // namespace

void replay_data(const activities::Scenario& sc, const ReplicationResult& rep,
                 const ReportOptions& opt, ordered_json& data) {
  const std::vector<std::size_t> chosen =
      select_trips(rep.trips, std::max<std::size_t>(opt.max_trips, 1));
  std::vector<char> embedded(rep.trips.size(), 0);
  ordered_json trips = ordered_json::array();
  for (std::size_t i : chosen) {
    embedded[i] = 1;
    trips.push_back(trip_json(sc, rep, i, opt));
  }
  const std::vector<Window> windows = trip_windows(rep, chosen, opt.window_pad);
  const double tol = opt.knot_tolerance * site_diagonal(sc);
  std::size_t knots_in = 0, knots_out = 0;
  data["bodies"] = bodies_json(sc, rep, windows, tol, knots_in, knots_out);
  // Only a run with machines gets the key: other pages keep their bytes.
  if (ordered_json machines = machines_json(sc, rep, windows, data["bodies"]); !machines.empty())
    data["machines"] = std::move(machines);
  data["trips"] = trips;
  data["conflicts"] = conflicts_json(rep, embedded, opt.max_conflicts);
  data["workers"] = workers_json(sc, rep);
  data["conflict_histogram"] = histogram_json(rep, std::max(opt.histogram_bins, 1));
  ordered_json ws = ordered_json::array();
  double replay_span = 0.0;
  for (const Window& w : windows) {
    ws.push_back({quantize(w.t0), quantize(w.t1)});
    replay_span += w.t1 - w.t0;
  }
  data["windows"] = ws;
  data["thinning"] = {{"trips_total", rep.trips.size()},
                      {"trips_embedded", chosen.size()},
                      {"max_trips", opt.max_trips},
                      {"window_pad", opt.window_pad},
                      {"windows", windows.size()},
                      {"replay_seconds", quantize(replay_span)},
                      {"knot_tolerance", quantize(tol, 4)},
                      {"knots_total", knots_in},
                      {"knots_embedded", knots_out},
                      {"conflicts_total", rep.conflicts.size()},
                      {"conflicts_embedded", data["conflicts"].size()},
                      {"max_region_pieces", opt.max_region_pieces}};
}

}  // namespace sitesim::cli::report
