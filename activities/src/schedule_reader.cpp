// workers, their trips, and the activities of the project schedule.
#include "scenario_parser.h"

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/depth_first_search.hpp>

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

namespace sitesim::activities::detail {

std::optional<Trip> ScenarioParser::trip(const Field& f, const std::vector<std::string>& present) {
  Trip t;
  t.mark = mark_of(f.node);
  bool ok = true;
  const Field from = r_.child(f, "from"), to = r_.child(f, "to"), path = r_.child(f, "path");
  if (path.present() && (from.present() || to.present())) {
    r_.diags().error(f.node, f.path, "a trip has either 'from' and 'to' or a 'path', not both");
    return std::nullopt;
  }
  if (path.present()) {
    auto pts = route(path);
    if (!pts) return std::nullopt;
    t.path = *pts;
    for (std::size_t k = 0; k < pts->size(); ++k)
      check_in_free_space(r_.item(path, k), (*pts)[k], present);
    check_route_free(path, *pts, present);
  } else if (!from.present() && !to.present()) {
    r_.diags().error(f.node, f.path, "a trip needs 'from' and 'to', or a 'path'");
    return std::nullopt;
  } else {
    for (auto [field, dest, name] :
         {std::tuple{&from, &t.from, &t.from_name}, std::tuple{&to, &t.to, &t.to_name}}) {
      auto p = r_.require(*field) ? r_.point(*field, &sc_.site) : std::nullopt;
      if (!p) {
        ok = false;
        continue;
      }
      *dest = *p;
      *name = field->node.IsScalar() ? field->node.Scalar() : "";
      check_in_free_space(*field, *p, present);
    }
  }
  const Field depart = r_.child(f, "depart"), every = r_.child(f, "every");
  const Field start = r_.child(f, "start"), until = r_.child(f, "until");
  if (every.present()) {
    if (depart.present()) {
      r_.diags().error(depart.node, depart.path,
                       "a recurring trip ('every') uses 'start', not 'depart'");
      ok = false;
    }
    auto e = r_.duration(every);
    if (e && r_.positive(every, *e))
      t.every = *e;
    else
      ok = false;
    if (start.present()) {
      if (auto v = r_.duration(start))
        t.start = *v;
      else
        ok = false;
    }
    if (until.present()) {
      auto v = r_.duration(until);
      if (v && *v <= t.start) {
        r_.diags().error(until.node, until.path,
                         "must be after 'start' (got until " + fmt_seconds(*v) + ", start " +
                             fmt_seconds(t.start) + ")");
        ok = false;
      }
      if (v)
        t.until = *v;
      else
        ok = false;
    }
  } else {
    for (const Field* only_recurring : {&start, &until}) {
      if (only_recurring->present()) {
        r_.diags().error(only_recurring->node, only_recurring->path,
                         "only a recurring trip (with 'every') has this key");
        ok = false;
      }
    }
    if (depart.present()) {
      if (auto v = r_.duration(depart))
        t.depart = *v;
      else
        ok = false;
    }
  }
  if (!ok) return std::nullopt;
  warn_round_trip(f, t);
  return t;
}

std::vector<Field> ScenarioParser::work_at_fields(const Field& f, const char* section) {
  std::vector<Field> out;
  if (f.node.IsMap()) {
    if (r_.expect_map(f, section)) out.push_back(f);
    return out;
  }
  if (!r_.expect_sequence(f)) return out;
  for (std::size_t k = 0; k < f.node.size(); ++k)
    if (const Field e = r_.item(f, k); r_.expect_map(e, section)) out.push_back(e);
  return out;
}

std::optional<WorkAt> ScenarioParser::work_at_entry(const Field& f,
                                                    const std::vector<std::string>& present) {
  WorkAt w;
  w.mark = mark_of(f.node);
  bool ok = true;
  const Field point = r_.child(f, "point"), poly = r_.child(f, "polygon");
  if (point.present() == poly.present()) {
    r_.diags().error(f.node, f.path, "stationary work needs exactly one of 'point' or 'polygon'");
    ok = false;
  } else if (point.present()) {
    if (auto p = r_.point(point, &sc_.site)) {
      w.point = *p;
      w.point_name = point.node.IsScalar() ? point.node.Scalar() : "";
      check_in_free_space(point, *p, present);
    } else {
      ok = false;
    }
  } else if (auto a = r_.polygon(poly, &sc_.site)) {
    w.area = *a;
    if (!inside_site(w.area)) {
      r_.diags().error(poly.node, poly.path, "the work area is not inside the site boundary");
      ok = false;
    }
  } else {
    ok = false;
  }
  if (const Field from = r_.child(f, "from"); from.present()) {
    if (auto v = r_.duration(from))
      w.from = *v;
    else
      ok = false;
  }
  if (const Field until = r_.child(f, "until"); until.present()) {
    auto v = r_.duration(until);
    if (v && *v <= w.from) {
      r_.diags().error(until.node, until.path,
                       "must be after 'from' (got until " + fmt_seconds(*v) + ", from " +
                           fmt_seconds(w.from) + ")");
      ok = false;
    }
    if (v)
      w.until = *v;
    else
      ok = false;
  }
  w.on_calendar = on_calendar(f);
  if (!ok) return std::nullopt;
  return w;
}

void ScenarioParser::workers(const Field& f) {
  if (!r_.expect_sequence(f)) return;
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    const Field w = r_.item(f, i);
    if (!r_.expect_map(w, "workers.*")) continue;
    Worker wk;
    wk.mark = mark_of(w.node);
    wk.id = entry_id(w, "worker");
    positive_numbers(w, {{"radius", &wk.radius}, {"speed", &wk.speed}});
    warn_fast(w, wk.speed, 3.0, "a worker walks");
    if (const Field trips = r_.child(w, "trips"); trips.present() && r_.expect_sequence(trips)) {
      for (std::size_t k = 0; k < trips.node.size(); ++k) {
        const Field tf = r_.item(trips, k);
        if (!r_.expect_map(tf, "workers.*.trips.*")) {
          continue;
        }
        if (auto t = trip(tf, {})) wk.trips.push_back(*t);
      }
    }
    if (const Field wa = r_.child(w, "work_at"); wa.present()) {
      for (const Field& e : work_at_fields(wa, "workers.*.work_at.*"))
        if (auto x = work_at_entry(e, {})) wk.work_at.push_back(*x);
    }
    // Kept even when invalid (the scenario is then rejected anyway), so that
    // references to it do not cascade into "unknown" errors.
    if (!wk.id.empty()) sc_.workers.push_back(std::move(wk));
  }
}

LayoutEffect ScenarioParser::layout_effect(const Field& f) {
  LayoutEffect out;
  if (!r_.expect_map(f, "activities.*.layout")) return out;
  const IdList& ids = ids_["obstacle"];
  for (auto [key, dest] : {std::pair{"add", &out.add}, std::pair{"remove", &out.remove}}) {
    const Field list = r_.child(f, key);
    if (!list.present() || !r_.expect_sequence(list)) continue;
    for (std::size_t i = 0; i < list.node.size(); ++i) {
      const Field item = r_.item(list, i);
      if (auto id = r_.string(item); id && known(item, *id, ids, "obstacle")) dest->push_back(*id);
    }
  }
  return out;
}

void ScenarioParser::precedence(const Field& f, const IdList& ids, Activity& a) {
  if (!r_.expect_sequence(f)) return;
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    const Field p = r_.item(f, i);
    Precedence pr;
    Field idf = p;
    if (p.node.IsMap()) {
      if (!r_.expect_map(p, "activities.*.after.*")) continue;
      idf = r_.child(p, "id");
      if (!r_.require(idf)) continue;
      if (const Field lag = r_.child(p, "lag"); lag.present()) {
        auto v = r_.duration(lag);
        if (!v) continue;
        pr.lag = *v;
      }
    }
    auto id = r_.string(idf);
    if (!id || !known(idf, *id, ids, "activity")) continue;
    if (*id == a.id) {
      r_.diags().error(idf.node, idf.path, "activity '" + a.id + "' cannot come after itself");
      continue;
    }
    pr.id = *id;
    a.after.push_back(pr);
  }
}

std::optional<Activity> ScenarioParser::activity(const Field& f, const IdList& ids) {
  if (!r_.expect_map(f, "activities.*")) return std::nullopt;
  Activity a;
  a.mark = mark_of(f.node);
  bool ok = true;
  const Field id = r_.child(f, "id");
  if (auto v = r_.require(id) ? r_.id(id) : std::nullopt)
    a.id = *v;
  else
    return std::nullopt;
  if (const Field after = r_.child(f, "after"); after.present()) precedence(after, ids, a);
  const Field dur = r_.child(f, "duration"), work = r_.child(f, "work");
  if (dur.present() == work.present()) {
    r_.diags().error(f.node, f.path, "an activity needs exactly one of 'duration' or 'work'");
    ok = false;
  } else if (dur.present()) {
    a.duration = r_.distribution(dur);
    ok = ok && a.duration.has_value();
  } else {
    a.work = fleet_work(work);
    ok = a.work.has_value();
  }
  ok = activity_effects(f, a) && ok;
  a.on_calendar = on_calendar(f);
  if (!ok) return std::nullopt;
  return a;
}

std::optional<Work> ScenarioParser::fleet_work(const Field& f) {
  if (!r_.expect_map(f, "activities.*.work")) return std::nullopt;
  const Field fl = r_.child(f, "fleet"), cy = r_.child(f, "cycles");
  auto name = r_.require(fl) ? r_.string(fl) : std::nullopt;
  auto cycles = r_.require(cy) ? r_.integer(cy) : std::nullopt;
  if (name && known(fl, *name, ids_["fleet"], "fleet") && cycles &&
      r_.positive(cy, double(*cycles)))
    return Work{*name, *cycles};
  return std::nullopt;
}

bool ScenarioParser::activity_effects(const Field& f, Activity& a) {
  bool ok = true;
  if (const Field lay = r_.child(f, "layout"); lay.present()) a.layout = layout_effect(lay);
  if (const Field fin = r_.child(f, "on_finish"); fin.present()) a.on_finish = layout_effect(fin);
  if (const Field trips = r_.child(f, "trips"); trips.present() && r_.expect_sequence(trips)) {
    for (std::size_t k = 0; k < trips.node.size(); ++k) {
      const Field tf = r_.item(trips, k);
      if (!r_.expect_map(tf, "activities.*.trips.*")) {
        ok = false;
        continue;
      }
      const Field wf = r_.child(tf, "worker");
      auto wname = r_.require(wf) ? r_.string(wf) : std::nullopt;
      bool wok = wname && known(wf, *wname, ids_["worker"], "worker");
      auto t = trip(tf, a.layout.add);
      if (wok && t)
        a.trips.push_back({*wname, *t});
      else
        ok = false;
    }
  }
  if (const Field wa = r_.child(f, "work_at"); wa.present()) {
    for (const Field& e : work_at_fields(wa, "activities.*.work_at.*")) {
      const Field wf = r_.child(e, "worker");
      auto wname = r_.require(wf) ? r_.string(wf) : std::nullopt;
      const bool wok = wname && known(wf, *wname, ids_["worker"], "worker");
      auto x = work_at_entry(e, a.layout.add);
      if (wok && x)
        a.work_at.push_back({*wname, *x});
      else
        ok = false;
    }
  }
  return ok;
}

void ScenarioParser::activities(const Field& f) {
  if (!r_.expect_sequence(f)) return;
  IdList& ids = ids_["activity"];  // collected first: `after` may name a later activity
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    const Field idf = r_.child(r_.item(f, i), "id");
    if (!idf.node.IsScalar()) continue;
    const std::string& id = idf.node.Scalar();
    if (!ids.add(id)) r_.diags().error(idf.node, idf.path, "duplicate activity id '" + id + "'");
  }
  std::unordered_set<std::string> kept;  // the first of duplicate ids
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    if (auto a = activity(r_.item(f, i), ids)) {
      if (kept.insert(a->id).second) {
        sc_.activities.push_back(std::move(*a));
        activity_nodes_.push_back(f.node[i]);
      }
    }
  }
  check_cycles(f);
}

namespace {
// Records the first back edge found by depth-first search: it closes a cycle.
struct CycleFinder : boost::default_dfs_visitor {
  std::vector<std::size_t>* parent;
  std::vector<std::size_t>* cycle;
  template <class Edge, class Graph>
  void tree_edge(Edge e, const Graph& g) {
    (*parent)[boost::target(e, g)] = boost::source(e, g);
  }
  template <class Edge, class Graph>
  void back_edge(Edge e, const Graph& g) {
    if (!cycle->empty()) return;
    std::size_t v = boost::source(e, g);
    const std::size_t top = boost::target(e, g);
    cycle->push_back(top);
    for (std::size_t guard = 0; v != top && guard < parent->size(); ++guard) {
      cycle->push_back(v);
      v = (*parent)[v];
    }
    std::reverse(cycle->begin() + 1, cycle->end());
  }
};
}  // namespace

void ScenarioParser::check_cycles(const Field& f, const std::string& source) {
  // Edge predecessor -> successor; a back edge closes a precedence cycle.
  using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS>;
  const auto& acts = sc_.activities;
  Graph g(acts.size());
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < acts.size(); ++i) index.emplace(acts[i].id, i);
  for (std::size_t i = 0; i < acts.size(); ++i) {
    for (const auto& p : acts[i].after)
      if (auto it = index.find(p.id); it != index.end()) boost::add_edge(it->second, i, g);
  }
  std::vector<std::size_t> parent(acts.size()), cycle;
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  CycleFinder vis;
  vis.parent = &parent;
  vis.cycle = &cycle;
  boost::depth_first_search(g, boost::visitor(vis));
  if (cycle.empty()) return;
  // An imported activity is named with its line in the schedule file.
  const auto name = [&](std::size_t v) {
    const auto line = imported_lines_.find(acts[v].id);
    return line == imported_lines_.end()
               ? acts[v].id
               : acts[v].id + " (line " + std::to_string(line->second) + ")";
  };
  std::string names;
  for (std::size_t v : cycle) names += name(v) + " -> ";
  names += name(cycle.front());
  r_.diags().error_at(
      acts[cycle.front()].mark, f.path,
      source + "precedence cycle (each must finish before the next starts): " + names);
}

}  // namespace sitesim::activities::detail
