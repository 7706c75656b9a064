// summary.json and sweep records say what was run: the sitesim version and the
// scenario's content hash (FNV-1a 64 of the scenario file's bytes, then those
// of its site.dxf drawing), computed here independently from the files.
#include "cli_helpers.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>

namespace sitesim::test {
namespace {

namespace fs = std::filesystem;

std::string fnv1a64(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return std::string("fnv1a64:") + buf;
}

TEST(Provenance, Fnv1a64ReferenceVectors) {  // the published test vectors of the hash itself
  EXPECT_EQ(fnv1a64(""), "fnv1a64:cbf29ce484222325");
  EXPECT_EQ(fnv1a64("a"), "fnv1a64:af63dc4c8601ec8c");
}

const char* kDrawing =
    "0\nSECTION\n2\nENTITIES\n0\nLWPOLYLINE\n5\nA1\n8\nSITE\n90\n4\n70\n1\n10\n0\n20\n0\n10\n60\n20"
    "\n0\n10\n60\n20\n40\n"
    "10\n0\n20\n40\n0\nENDSEC\n0\nEOF\n";

nlohmann::json summary_of(const fs::path& scenario, const fs::path& dir) {
  const auto r = run_sitesim(
      "run " + scenario.string() + " -o " + (dir / "out").string() + " --quiet --no-report",
      dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
}

TEST(Provenance, SummaryCarriesVersionAndHashOfScenarioAndDrawing) {
  const fs::path dir = scratch_dir("provenance");
  std::ofstream(dir / "plan.dxf", std::ios::binary) << kDrawing;
  const std::string yaml =
      "sitesim: 1\nsite:\n  dxf: plan.dxf\n  scale: 1\n  layers: {boundary: SITE}\n";
  std::ofstream(dir / "s.yaml", std::ios::binary) << yaml;
  const auto version = run_sitesim("--version", dir.string());
  const nlohmann::json j = summary_of(dir / "s.yaml", dir);
  EXPECT_EQ("sitesim " + j.at("sitesim_version").get<std::string>() + "\n", version.out);
  EXPECT_EQ(j.at("scenario_hash"), fnv1a64(yaml + kDrawing));
  // An edited drawing is another input: another hash, though the YAML is the same.
  std::ofstream(dir / "plan.dxf", std::ios::binary | std::ios::app) << "999\nedited\n";
  const nlohmann::json k = summary_of(dir / "s.yaml", dir);
  EXPECT_NE(k.at("scenario_hash"), j.at("scenario_hash"));
  EXPECT_EQ(k.at("scenario_hash"), fnv1a64(yaml + kDrawing + "999\nedited\n"));
}

TEST(Provenance, SweepRecordsCarryTheSameHashAndVersion) {
  const fs::path dir = scratch_dir("provenance-sweep");
  std::ofstream(dir / "plan.dxf", std::ios::binary) << kDrawing;
  const std::string yaml =
      "sitesim: 1\nsite:\n  dxf: plan.dxf\n  scale: 1\n  layers: {boundary: SITE}\n"
      "run: {seed: 1}\n";
  std::ofstream(dir / "s.yaml", std::ios::binary) << yaml;
  const auto r = run_sitesim("sweep " + (dir / "s.yaml").string() + " --set run.seed=1,2 -o " +
                                 (dir / "sweep").string() + " --quiet",
                             dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::size_t records = 0;
  for (const auto& e : fs::directory_iterator(dir / "sweep" / "runs")) {
    const auto rec = nlohmann::json::parse(read_file(e.path()));
    EXPECT_EQ(rec.at("fingerprint").at("scenario_hash"), fnv1a64(yaml + kDrawing)) << e.path();
    EXPECT_FALSE(rec.at("fingerprint").at("version").get<std::string>().empty());
    ++records;
  }
  EXPECT_EQ(records, 2u);
}

}  // namespace
}  // namespace sitesim::test
