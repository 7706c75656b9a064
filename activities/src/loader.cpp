#include "sitesim/activities/loader.h"

#include "input_file.h"
#include "input_guard.h"
#include "overrides.h"
#include "scenario_parser.h"

#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace sitesim::activities {
namespace {

using detail::Diagnostics;
using detail::Field;

LoadResult finish(Diagnostics& diags, std::optional<Scenario> scenario) {
  LoadResult out;
  const bool ok = !diags.has_errors();
  out.diagnostics = diags.take();  // in file order, at most kMaxDiagnostics and a count of the rest
  if (ok) out.scenario = std::move(scenario);
  return out;
}

// Counts a stream's documents without building them. yaml-cpp 0.7's parser
// can return an empty document at the same position forever (a lone ','
// after or instead of a document), which makes YAML::LoadAll allocate without
// end; a document that starts where the previous one did is that loop.
class DocumentCounter : public YAML::EventHandler {
 public:
  int count = 0;
  bool stuck = false;
  YAML::Mark second;  ///< where the second document starts
  YAML::Mark last;    ///< where the last document starts
  void OnDocumentStart(const YAML::Mark& m) override {
    stuck = stuck || (count > 0 && m.pos == last.pos);
    if (++count == 2) second = m;
    last = m;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

SourceMark source_mark(const YAML::Mark& m) { return {m.line + 1, m.column + 1}; }

// The one document of the file. The counting pass costs a second parse
// without nodes; it is what keeps the parser's endless loop out.
std::optional<YAML::Node> parse_yaml(const std::string& text, Diagnostics& diags) {
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter docs;
    while (!docs.stuck && parser.HandleNextDocument(docs)) {}
    if (docs.stuck) {
      diags.error_at(source_mark(docs.last), "",
                     "YAML syntax error: unexpected character (no document starts here)");
      return std::nullopt;
    }
    if (docs.count > 1) {
      diags.error_at(
          source_mark(docs.second), "",
          "the file holds " + std::to_string(docs.count) + " YAML documents; a scenario is one");
      return std::nullopt;
    }
    YAML::Node root = YAML::Load(text);
    if (docs.count == 0 || root.IsNull()) {
      diags.error_at(
          {}, "",
          "the file holds no YAML document (expected a scenario map starting with 'sitesim: 1')");
      return std::nullopt;
    }
    return root;
  } catch (const YAML::Exception& e) {
    const SourceMark m = e.mark.is_null() ? SourceMark{} : source_mark(e.mark);
    // A tab in the indentation is the usual cause, and yaml-cpp does not name it.
    if (const auto tab = detail::tab_in_indentation(text, e.mark.is_null() ? INT32_MAX : m.line)) {
      diags.error_at(
          *tab, "",
          "YAML syntax error: tab character in the indentation (YAML indents with spaces only)");
      return std::nullopt;
    }
    diags.error_at(m, "", "YAML syntax error: " + e.msg);
    return std::nullopt;
  }
}

}  // namespace

LoadResult load_scenario_text(const std::string& text, const std::string& name,
                              const std::vector<Override>& overrides) {
  Diagnostics diags(name);
  if (text.size() > detail::kMaxScenarioBytes) {
    diags.error_at({}, "",
                   "the file is too large (" + std::to_string(text.size()) +
                       " bytes; the limit is " + std::to_string(detail::kMaxScenarioBytes >> 20) +
                       " MiB)");
    return finish(diags, std::nullopt);
  }
  if (!detail::check_scenario_text(text, diags)) return finish(diags, std::nullopt);
  auto root = parse_yaml(text, diags);
  if (!root) return finish(diags, std::nullopt);
  if (!root->IsMap()) {
    diags.error(
        *root, "",
        "expected a scenario map starting with 'sitesim: 1', found " + detail::describe(*root));
    return finish(diags, std::nullopt);
  }
  for (const Override& o : overrides) detail::apply_override(*root, o, diags);
  if (diags.has_errors()) return finish(diags, std::nullopt);
  Scenario sc;
  sc.file = name;
  sc.name = std::filesystem::path(name).stem().string();
  detail::ScenarioParser(diags, sc).parse(*root);
  return finish(diags, std::move(sc));
}

LoadResult load_scenario_file(const std::string& path) { return load_scenario_file(path, {}); }

LoadResult load_scenario_file(const std::string& path, const std::vector<Override>& overrides) {
  std::ifstream in;
  if (std::string error; !detail::open_input_file(path, detail::kMaxScenarioBytes, in, error)) {
    Diagnostics diags(path);
    diags.error_at({}, "", error);
    return finish(diags, std::nullopt);
  }
  std::ostringstream buf;
  buf << in.rdbuf();
  return load_scenario_text(buf.str(), path, overrides);
}

Scenario load_scenario_or_throw(const std::string& path) {
  LoadResult r = load_scenario_file(path);
  if (!r.scenario) throw ScenarioError(std::move(r.diagnostics));
  return std::move(*r.scenario);
}

namespace detail {

void ScenarioParser::parse(const YAML::Node& root) {
  const Field top{root, "", root};
  r_.expect_map(top, "");
  header(top);
  if (const Field f = r_.child(top, "calendar"); f.present()) calendar(f);
  site(r_.child(top, "site"));
  if (const Field f = r_.child(top, "resources"); f.present()) resources(f);
  if (const Field f = r_.child(top, "equipment"); f.present()) equipment(f);
  if (const Field f = r_.child(top, "fleets"); f.present()) fleets(f);
  if (const Field f = r_.child(top, "machines"); f.present()) machines(f);
  if (const Field f = r_.child(top, "workers"); f.present()) workers(f);
  if (const Field f = r_.child(top, "activities"); f.present()) activities(f);
  if (const Field f = r_.child(top, "schedule"); f.present()) {
    if (r_.child(top, "activities").present())
      r_.diags().error(f.node, f.path,
                       "the activities come from 'schedule' or from 'activities', not both");
    else
      schedule(f);
  }
  check_roads();
  check_driven_routes();
  check_queue_lines(top);
  if (const Field f = r_.child(top, "planning"); f.present()) planning(f);
  if (const Field f = r_.child(top, "run"); f.present()) run(f);
  if (const Field f = r_.child(top, "expect"); f.present()) expect(f);
  check_limits(top);
}

}  // namespace detail
}  // namespace sitesim::activities
