// MS Project's XML (MSPDI): Project/Tasks/Task with UID, Name, Duration
// (ISO 8601, working time), Milestone, Summary, OutlineLevel and
// PredecessorLink (PredecessorUID, Type 0=FF 1=FS 2=SF 3=SS, LinkLag in
// tenths of a minute, LagFormat); docs/scenario-format.md, section 9.6.
#include "schedule_import.h"

#include <charconv>
#include <cmath>
#include <map>
#include <regex>
#include <unordered_map>

namespace sitesim::activities::detail {
namespace {

std::optional<long long> whole(const std::string& s) {
  long long v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

std::string at(const xmlNode* n) { return "line " + std::to_string(xml_line(n)) + ": "; }

struct Task {
  const xmlNode* node = nullptr;
  std::string uid;
  std::string name;
  long long level = 1;
  bool summary = false;
  bool milestone = false;
  double duration = 0.0;
};

const char* link_type_name(long long t) {
  switch (t) {
    case 0:
      return "finish-to-finish (FF, Type 0)";
    case 2:
      return "start-to-finish (SF, Type 2)";
    case 3:
      return "start-to-start (SS, Type 3)";
    default:
      return "of an unknown Type";
  }
}

}  // namespace

std::optional<double> parse_iso_duration(const std::string& text) {
  static const std::regex form(
      R"(P(?:(\d+(?:\.\d+)?)D)?(?:T(?:(\d+(?:\.\d+)?)H)?(?:(\d+(?:\.\d+)?)M)?(?:(\d+(?:\.\d+)?)S)?)?)");
  std::smatch m;
  if (text.size() > 64 || text == "P" || text == "PT" || !std::regex_match(text, m, form))
    return std::nullopt;
  if (!text.empty() && text.back() == 'T') return std::nullopt;
  static const double unit[] = {0.0, 86400.0, 3600.0, 60.0, 1.0};
  double s = 0.0;
  for (int k = 1; k <= 4; ++k)
    if (m[k].matched) s += std::stod(m[k].str()) * unit[k];
  if (!std::isfinite(s)) return std::nullopt;
  return s;
}

std::optional<ImportedSchedule> read_mspdi(const xmlDoc& doc, std::string& error) {
  const xmlNode* root = xmlDocGetRootElement(const_cast<xmlDoc*>(&doc));
  if (xml_name(root) != "Project") {
    error = at(root) + "the root element is <" + xml_name(root) +
            ">, not MSPDI's <Project> (format: mspdi)";
    return std::nullopt;
  }
  double hours_per_day = 8.0;
  if (const xmlNode* mpd = xml_child(root, "MinutesPerDay")) {
    auto v = whole(xml_text(mpd));
    if (!v || *v < 1 || *v > 1440) {
      error = at(mpd) + "MinutesPerDay must be a whole number from 1 to 1440, found '" +
              xml_text(mpd) + "'";
      return std::nullopt;
    }
    hours_per_day = static_cast<double>(*v) / 60.0;
  }
  std::vector<Task> tasks;
  std::unordered_map<std::string, std::size_t> by_uid;
  const std::vector<const xmlNode*> nodes = xml_children(xml_child(root, "Tasks"), "Task");
  if (nodes.size() > kMaxImportedActivities) {
    error = "the file holds " + std::to_string(nodes.size()) + " tasks; the limit is " +
            std::to_string(kMaxImportedActivities);
    return std::nullopt;
  }
  for (const xmlNode* n : nodes) {
    if (xml_child_text(n, "IsNull").value_or("0") == "1")
      continue;  // a blank row of the task sheet
    Task t;
    t.node = n;
    const auto uid = xml_child_text(n, "UID");
    if (!uid || !whole(*uid)) {
      error = at(n) + "a Task without a whole-number UID" +
              (uid ? " (found '" + *uid + "')" : std::string());
      return std::nullopt;
    }
    t.uid = std::to_string(*whole(*uid));
    t.name = xml_child_text(n, "Name").value_or("");
    if (auto lv = xml_child_text(n, "OutlineLevel")) {
      auto v = whole(*lv);
      if (!v || *v < 0 || *v > 1000) {
        error = at(n) + "task UID " + t.uid +
                ": OutlineLevel must be a whole number from 0 to 1000, found '" + *lv + "'";
        return std::nullopt;
      }
      t.level = *v;
    }
    if (t.level == 0 || t.uid == "0") continue;  // the project summary task
    t.summary = xml_child_text(n, "Summary").value_or("0") == "1";
    t.milestone = xml_child_text(n, "Milestone").value_or("0") == "1";
    if (!t.summary) {
      const auto d = xml_child_text(n, "Duration");
      auto s = d ? parse_iso_duration(*d) : std::nullopt;
      if (!s) {
        error = at(n) + "task UID " + t.uid + ": " +
                (d ? "Duration '" + *d + "' is not an ISO 8601 duration such as PT8H0M0S"
                   : std::string("no Duration"));
        return std::nullopt;
      }
      if (*s > 1e12) {
        error = at(n) + "task UID " + t.uid + ": Duration " + *d + " is beyond 1e12 s";
        return std::nullopt;
      }
      t.duration = *s;
    }
    if (!by_uid.emplace(t.uid, tasks.size()).second) {
      error = at(n) + "duplicate task UID " + t.uid + " (also at line " +
              std::to_string(xml_line(tasks[by_uid[t.uid]].node)) + ")";
      return std::nullopt;
    }
    tasks.push_back(std::move(t));
  }
  // The tasks a link to or from task i stands for: i itself, or for a summary
  // task the tasks below it in the outline that are not summaries. Found on
  // first use and kept, at most kMaxImportedLinks in all: nested summaries
  // each holding every task below them would otherwise fill memory.
  std::vector<std::optional<std::vector<std::size_t>>> leaf_cache(tasks.size());
  std::size_t kept_leaves = 0;
  const auto leaves = [&](std::size_t i) -> const std::vector<std::size_t>* {
    if (leaf_cache[i]) return &*leaf_cache[i];
    std::vector<std::size_t> out;
    if (!tasks[i].summary) out.push_back(i);
    for (std::size_t j = i + 1;
         tasks[i].summary && j < tasks.size() && tasks[j].level > tasks[i].level; ++j)
      if (!tasks[j].summary) out.push_back(j);
    if ((kept_leaves += out.size()) > kMaxImportedLinks) return nullptr;
    leaf_cache[i] = std::move(out);
    return &*leaf_cache[i];
  };
  // Links, per successor: predecessor index -> the largest lag (two links
  // between the same tasks bind as the longer one).
  std::vector<std::map<std::size_t, double>> lag_of(tasks.size());
  std::vector<std::vector<std::size_t>> order(tasks.size());
  std::size_t links = 0;
  for (std::size_t s = 0; s < tasks.size(); ++s) {
    const Task& t = tasks[s];
    for (const xmlNode* l : xml_children(t.node, "PredecessorLink")) {
      const std::string who = at(l) + "task UID " + t.uid + ": the link";
      const auto pu = xml_child_text(l, "PredecessorUID");
      auto pv = pu ? whole(*pu) : std::nullopt;
      if (!pv) {
        error = who + " has no whole-number PredecessorUID";
        return std::nullopt;
      }
      const std::string pred = std::to_string(*pv);
      if (xml_child_text(l, "CrossProject").value_or("0") == "1") {
        error =
            who + " from UID " + pred + " is to another project (CrossProject); import one project";
        return std::nullopt;
      }
      const auto it = by_uid.find(pred);
      if (it == by_uid.end()) {
        error = who + " names PredecessorUID " + pred + ", which is no task of the file";
        return std::nullopt;
      }
      const auto type = whole(xml_child_text(l, "Type").value_or("1"));
      if (!type || *type != 1) {
        error = who + " from UID " + pred + " is " +
                (type ? link_type_name(*type) : "of an unknown Type") +
                "; sitesim's precedence is finish-to-start (FS, Type 1) only";
        return std::nullopt;
      }
      double lag = 0.0;
      if (auto lf = xml_child_text(l, "LagFormat");
          lf && (*lf == "19" || *lf == "20" || *lf == "51" || *lf == "52")) {
        error = who + " from UID " + pred +
                " has a lag in percent of the predecessor's duration (LagFormat " + *lf +
                "); give it as a time";
        return std::nullopt;
      }
      if (auto ll = xml_child_text(l, "LinkLag")) {
        auto v = whole(*ll);
        if (!v || *v < 0 || *v > 6'000'000'000'000LL) {
          error = who + " from UID " + pred +
                  ": LinkLag must be a whole number of tenths of a minute from 0 to 6e12, found '" +
                  *ll + "' (sitesim has no negative lags, leads)";
          return std::nullopt;
        }
        lag = static_cast<double>(*v) * 6.0;  // tenths of a minute
      }
      const std::vector<std::size_t>* from = leaves(it->second);
      const std::vector<std::size_t>* to = from ? leaves(s) : nullptr;
      if (!to) {
        error = "the summary tasks the links name stand for more than " +
                std::to_string(kMaxImportedLinks) + " tasks in all";
        return std::nullopt;
      }
      for (std::size_t p : *from) {
        for (std::size_t q : *to) {
          if (p == q) {
            error = who + " from UID " + pred + " makes task UID " + tasks[p].uid +
                    " come after itself (through a summary task)";
            return std::nullopt;
          }
          auto [slot, fresh] = lag_of[q].emplace(p, lag);
          if (fresh) {
            order[q].push_back(p);
            if (++links > kMaxImportedLinks) {
              error =
                  "the links expand (summary tasks stand for every task below them) to more than " +
                  std::to_string(kMaxImportedLinks) + " precedences";
              return std::nullopt;
            }
          } else {
            slot->second = std::max(slot->second, lag);
          }
        }
      }
    }
  }
  ImportedSchedule out;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const Task& t = tasks[i];
    if (t.summary) {
      out.summaries.emplace_back(t.uid, xml_line(t.node));
      continue;
    }
    ImportedActivity a{t.uid, t.name, t.duration, hours_per_day, t.milestone, {}, xml_line(t.node)};
    for (std::size_t p : order[i]) a.after.push_back({tasks[p].uid, lag_of[i][p], hours_per_day});
    out.activities.push_back(std::move(a));
  }
  return out;
}

}  // namespace sitesim::activities::detail
