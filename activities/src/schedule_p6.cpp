// Primavera P6's XML: APIBusinessObjects/Project with Activity (ObjectId, Id,
// Name, PlannedDuration in hours, Type, CalendarObjectId) and Relationship
// (PredecessorActivityObjectId, SuccessorActivityObjectId, Type "Finish to
// Start", Lag in hours); Calendar (ObjectId, HoursPerDay) at the top level or
// in the project. docs/scenario-format.md, section 9.6.
#include "number_text.h"
#include "schedule_import.h"

#include <cmath>
#include <map>
#include <unordered_map>

namespace sitesim::activities::detail {
namespace {

std::string at(const xmlNode* n) { return "line " + std::to_string(xml_line(n)) + ": "; }

// Hours as seconds: nullopt (with `error`) unless 0 <= hours and the seconds are 0 or in [1e-12, 1e12].
std::optional<double> hours(const xmlNode* where, const std::string& what, const std::string& text,
                            std::string& error) {
  auto v = finite_number(text);
  if (!v || *v < 0.0 || *v * 3600.0 > 1e12 || (*v > 0.0 && *v * 3600.0 < 1e-12)) {
    error = at(where) + what + " must be a number of hours from 0 to 2.7e8, found '" + text + "'" +
            (v && *v < 0.0 ? " (sitesim has no negative lags, leads)" : "");
    return std::nullopt;
  }
  return *v * 3600.0;
}

}  // namespace

std::optional<ImportedSchedule> read_p6(const xmlDoc& doc, std::string& error) {
  const xmlNode* root = xmlDocGetRootElement(const_cast<xmlDoc*>(&doc));
  if (xml_name(root) != "APIBusinessObjects") {
    error = at(root) + "the root element is <" + xml_name(root) +
            ">, not P6's <APIBusinessObjects> (format: p6)";
    return std::nullopt;
  }
  const auto projects = xml_children(root, "Project");
  if (projects.size() != 1) {
    error = projects.empty()
                ? "the file holds no <Project>"
                : at(projects[1]) + "the file holds " + std::to_string(projects.size()) +
                      " projects; export the one to simulate";
    return std::nullopt;
  }
  const xmlNode* project = projects[0];
  // Calendars: ObjectId -> working hours per day.
  std::unordered_map<std::string, double> calendars;
  for (const xmlNode* parent : {root, project}) {
    for (const xmlNode* c : xml_children(parent, "Calendar")) {
      const std::string id = xml_child_text(c, "ObjectId").value_or("");
      double h = 8.0;
      if (auto t = xml_child_text(c, "HoursPerDay")) {
        auto v = finite_number(*t);
        if (!v || *v <= 0.0 || *v > 24.0) {
          error = at(c) + "calendar " + id +
                  ": HoursPerDay must be a number above 0 and at most 24, found '" + *t + "'";
          return std::nullopt;
        }
        h = *v;
      }
      calendars[id] = h;
    }
  }
  // Looked up once: the project's children are all its activities and relationships.
  const auto default_calendar = xml_child_text(project, "ActivityDefaultCalendarObjectId");
  const auto calendar_hours = [&](const xmlNode* n, const std::string& who, double& h) {
    auto id = xml_child_text(n, "CalendarObjectId");
    if (!id) id = default_calendar;
    if (!id) return true;  // 8 h
    const auto it = calendars.find(*id);
    if (it == calendars.end()) {
      error = at(n) + who + ": CalendarObjectId " + *id + " is no <Calendar> of the file";
      return false;
    }
    h = it->second;
    return true;
  };
  const auto nodes = xml_children(project, "Activity");
  if (nodes.size() > kMaxImportedActivities) {
    error = "the file holds " + std::to_string(nodes.size()) + " activities; the limit is " +
            std::to_string(kMaxImportedActivities);
    return std::nullopt;
  }
  ImportedSchedule out;
  std::unordered_map<std::string, std::size_t> by_object;  // ObjectId -> index into out.activities
  for (const xmlNode* n : nodes) {
    ImportedActivity a;
    a.line = xml_line(n);
    const auto object = xml_child_text(n, "ObjectId");
    const auto id = xml_child_text(n, "Id");
    if (!object || object->empty() || !id || id->empty()) {
      error = at(n) + "an Activity without " +
              std::string(!object || object->empty() ? "an ObjectId" : "an Id");
      return std::nullopt;
    }
    a.id = *id;
    a.name = xml_child_text(n, "Name").value_or("");
    const std::string who = "activity " + a.id;
    const std::string type = xml_child_text(n, "Type").value_or("Task Dependent");
    if (type == "Level of Effort" || type == "WBS Summary") {
      error =
          at(n) + who + " is a '" + type +
          "' activity, whose dates follow other activities; sitesim imports tasks and milestones";
      return std::nullopt;
    }
    if (type != "Task Dependent" && type != "Resource Dependent" && type != "Start Milestone" &&
        type != "Finish Milestone") {
      error = at(n) + who + ": unknown activity Type '" + type + "'";
      return std::nullopt;
    }
    a.milestone = type == "Start Milestone" || type == "Finish Milestone";
    if (!a.milestone) {
      if (auto d = xml_child_text(n, "PlannedDuration")) {
        auto s = hours(n, who + ": PlannedDuration", *d, error);
        if (!s) return std::nullopt;
        a.duration = *s;
      }
    }
    if (!calendar_hours(n, who, a.hours_per_day)) return std::nullopt;
    if (!by_object.emplace(*object, out.activities.size()).second) {
      error = at(n) + who + ": duplicate ObjectId " + *object + " (also activity " +
              out.activities[by_object[*object]].id + ")";
      return std::nullopt;
    }
    out.activities.push_back(std::move(a));
  }
  std::vector<std::map<std::size_t, double>> lag_of(out.activities.size());
  std::size_t links = 0;
  for (const xmlNode* parent : {root, project}) {
    for (const xmlNode* r : xml_children(parent, "Relationship")) {
      const auto pred = xml_child_text(r, "PredecessorActivityObjectId");
      const auto succ = xml_child_text(r, "SuccessorActivityObjectId");
      const std::string who =
          "relationship " + xml_child_text(r, "ObjectId").value_or("without ObjectId");
      const auto p = pred ? by_object.find(*pred) : by_object.end();
      const auto s = succ ? by_object.find(*succ) : by_object.end();
      if (p == by_object.end() || s == by_object.end()) {
        const bool bad_pred = p == by_object.end();
        const auto& v = bad_pred ? pred : succ;
        error = at(r) + who + ": " +
                (bad_pred ? "PredecessorActivityObjectId " : "SuccessorActivityObjectId ") +
                (v ? "'" + *v + "' is no activity of the project" : std::string("is missing"));
        return std::nullopt;
      }
      ImportedActivity& to = out.activities[s->second];
      const ImportedActivity& from = out.activities[p->second];
      const std::string type = xml_child_text(r, "Type").value_or("Finish to Start");
      if (type != "Finish to Start") {
        error = at(r) + who + " (" + from.id + " -> " + to.id + ") is '" + type +
                "'; sitesim's precedence is 'Finish to Start' only";
        return std::nullopt;
      }
      if (p->second == s->second) {
        error = at(r) + who + ": activity " + to.id + " cannot come after itself";
        return std::nullopt;
      }
      double lag = 0.0;
      if (auto l = xml_child_text(r, "Lag")) {
        auto v = hours(r, who + ": Lag", *l, error);
        if (!v) return std::nullopt;
        lag = *v;
      }
      if (++links > kMaxImportedLinks) {
        error = "the file holds more than " + std::to_string(kMaxImportedLinks) + " relationships";
        return std::nullopt;
      }
      auto [slot, fresh] = lag_of[s->second].emplace(p->second, lag);
      if (fresh) {
        to.after.push_back(
            {from.id, lag, from.hours_per_day});  // P6 counts lags in the predecessor's calendar
      } else {
        slot->second = std::max(slot->second, lag);
        for (auto& l : to.after)
          if (l.id == from.id) l.lag = slot->second;
      }
    }
  }
  return out;
}

}  // namespace sitesim::activities::detail
