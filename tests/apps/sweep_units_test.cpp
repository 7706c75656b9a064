// Unit tests of the sweep's pure parts: value lists, the variant odometer,
// run indices, shards, record round trips and fingerprints.
#include "cli_util.h"
#include "sweep_record.h"
#include "sweep_spec.h"

#include <gtest/gtest.h>

#include <limits>

#include <cmath>
#include <random>
#include <set>

namespace sitesim::cli {
namespace {

TEST(SweepAxis, ExpandsAnIntegerRangeInclusive) {
  const SweepAxis a = parse_axis("fleets.trucks.count=2..5");
  EXPECT_EQ(a.key, "fleets.trucks.count");
  EXPECT_EQ(a.values, (std::vector<std::string>{"2", "3", "4", "5"}));
}

TEST(SweepAxis, KeepsAListInItsOrder) {
  EXPECT_EQ(parse_axis("k=15min,5,2h").values, (std::vector<std::string>{"15min", "5", "2h"}));
}

TEST(SweepAxis, RejectsAnEmptyRangeWithTheSpec) {
  try {
    parse_axis("fleets.trucks.count=5..3");
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(),
                 "--set fleets.trucks.count=5..3: empty range 5..3 (lo must not exceed hi)");
  }
}

TEST(SweepAxis, RejectsNonIntegerBoundsEmptyItemsAndMissingValues) {
  EXPECT_THROW(parse_axis("k=1.5..3"), UsageError);
  EXPECT_THROW(parse_axis("k=1,,3"), UsageError);
  EXPECT_THROW(parse_axis("k="), UsageError);
  EXPECT_THROW(parse_axis("=3"), UsageError);
  EXPECT_THROW(parse_axis("k"), UsageError);
}

TEST(SweepPlan, RejectsAKeySweptTwice) { EXPECT_THROW(make_plan({"a=1,2", "a=3"}, 1), UsageError); }

// Brute force: nested loops over the axes, last axis innermost, are the variants in order.
TEST(SweepPlan, VariantsAreTheOdometerOfTheAxesOnRandomPlans) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const int axes = 1 + static_cast<int>(rng() % 3);
    std::vector<std::string> specs;
    std::vector<int> sizes;
    for (int a = 0; a < axes; ++a) {
      sizes.push_back(1 + static_cast<int>(rng() % 4));
      specs.push_back("k" + std::to_string(a) + "=1.." + std::to_string(sizes.back()));
    }
    const int reps = 1 + static_cast<int>(rng() % 3);
    const SweepPlan plan = make_plan(specs, reps);
    std::vector<std::vector<std::string>> expected;
    std::vector<int> digit(static_cast<std::size_t>(axes), 0);
    for (;;) {
      std::vector<std::string> v;
      for (int d : digit) v.push_back(std::to_string(d + 1));
      expected.push_back(v);
      int a = axes - 1;
      while (a >= 0 && ++digit[static_cast<std::size_t>(a)] == sizes[static_cast<std::size_t>(a)])
        digit[static_cast<std::size_t>(a--)] = 0;
      if (a < 0) break;
    }
    ASSERT_EQ(plan.variants(), expected.size());
    ASSERT_EQ(plan.runs(), expected.size() * static_cast<std::size_t>(reps));
    for (std::size_t v = 0; v < expected.size(); ++v) ASSERT_EQ(plan.values_of(v), expected[v]);
    for (std::size_t i = 0; i < plan.runs(); ++i) {
      const RunId id = run_id(plan, i);
      ASSERT_EQ(
          id.variant * static_cast<std::size_t>(reps) + static_cast<std::size_t>(id.replication),
          i);
    }
  }
}

TEST(Shard, ShardsPartitionTheRunsOnRandomSizes) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    const std::size_t n = 1 + rng() % 9, runs = rng() % 50;
    std::vector<int> owners(runs, 0);
    for (std::size_t k = 1; k <= n; ++k) {
      const Shard s = parse_shard(std::to_string(k) + "/" + std::to_string(n));
      for (std::size_t i = 0; i < runs; ++i) owners[i] += s.holds(i) ? 1 : 0;
    }
    for (int o : owners) ASSERT_EQ(o, 1);
  }
}

TEST(Shard, RejectsOutOfRangeAndMalformedSlices) {
  for (const char* bad : {"4/3", "0/3", "1/0", "3", "a/b", "-1/3", "1/3x"})
    EXPECT_THROW(parse_shard(bad), UsageError) << bad;
  EXPECT_NO_THROW(parse_shard("3/3"));
}

RunRecord sample_record() {
  RunRecord r;
  r.fingerprint = {"a.yaml", "A", content_hash("x"), {"k=1..2"}, 2, 42, false, "0.1.0", 4};
  r.index = 3;
  r.variant = 1;
  r.replication = 1;
  r.seed = 42;
  r.values = {"2"};
  r.metrics = {
      {"makespan", 0.1 + 0.2}, {"trips.count", 7}, {"x", 1e-300}, {"y", 123456789.123456789}};
  return r;
}

TEST(RunRecord, SurvivesAJsonRoundTripBitForBit) {
  const RunRecord r = sample_record();
  const RunRecord back = record_from_json(nlohmann::json::parse(to_json(r).dump()), "t");
  EXPECT_EQ(back.metrics, r.metrics);  // exact double equality
  EXPECT_EQ(to_json(back).dump(), to_json(r).dump());
}

TEST(RunRecord, MissingFieldIsAnErrorNamingTheFile) {
  nlohmann::json j = nlohmann::json::parse(to_json(sample_record()).dump());
  j.erase("metrics");
  try {
    record_from_json(j, "runs/run-000003.json");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "runs/run-000003.json: not a sweep run record (no 'metrics')");
  }
}

std::string error_of(const nlohmann::json& j) {
  try {
    record_from_json(j, "runs/run-000003.json");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

// Any one figure changed by hand — a metric nudged in its last digit, a
// replication index, a swept value — is caught; the unedited record passes.
TEST(RunRecord, ChecksumDetectsEveryEditedFigureOnRandomEdits) {
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 300; ++trial) {
    RunRecord r = sample_record();
    std::uniform_real_distribution<double> value(-1e6, 1e6);
    for (int m = 0; m < 8; ++m) r.metrics["m" + std::to_string(m)] = value(rng);
    nlohmann::json j = nlohmann::json::parse(to_json(r).dump());
    ASSERT_EQ(error_of(j), "");
    switch (trial % 4) {
      case 0: {  // a metric's value, by one ulp
        auto it = std::next(r.metrics.begin(), static_cast<long>(rng() % r.metrics.size()));
        j["metrics"][it->first] = std::nextafter(it->second, 1e300);
        break;
      }
      case 1:
        j["metrics"].erase(
            std::next(r.metrics.begin(), static_cast<long>(rng() % r.metrics.size()))->first);
        break;
      case 2:
        j["metrics"]["added"] = 0.0;
        break;
      default:
        j["seed"] = r.seed + 1 + rng() % 1000;
        break;
    }
    EXPECT_NE(error_of(j).find("do not match its checksum"), std::string::npos)
        << "trial " << trial << ": " << error_of(j);
  }
}

TEST(RunRecord, MetricThatIsNotANumberIsNamed) {
  nlohmann::json j = nlohmann::json::parse(to_json(sample_record()).dump());
  j["metrics"]["makespan"] = "12";
  EXPECT_EQ(error_of(j), "runs/run-000003.json: metric 'makespan' is not a number (got \"12\")");
  j["metrics"]["makespan"] = nlohmann::json::array({1});
  EXPECT_EQ(error_of(j), "runs/run-000003.json: metric 'makespan' is not a number (got [1])");
}

// A figure absent in the replication (a cut run's makespan) is NaN in memory
// and null in the file; the checksum covers it like any value.
TEST(RunRecord, AbsentFigureIsNullAndCoveredByTheChecksum) {
  RunRecord r = sample_record();
  r.metrics["makespan"] = std::numeric_limits<double>::quiet_NaN();
  const std::string text = to_json(r).dump();
  EXPECT_NE(text.find("\"makespan\":null"), std::string::npos) << text;
  EXPECT_EQ(text.find("nan"), std::string::npos) << text;
  const RunRecord back = record_from_json(nlohmann::json::parse(text), "t");
  EXPECT_TRUE(std::isnan(back.metrics.at("makespan")));
  EXPECT_EQ(to_json(back).dump(), text);
  nlohmann::json edited = nlohmann::json::parse(text);
  edited["metrics"]["makespan"] = 0.0;  // a null turned into a number by hand
  EXPECT_NE(error_of(edited).find("do not match its checksum"), std::string::npos)
      << error_of(edited);
  nlohmann::json nulled = nlohmann::json::parse(to_json(sample_record()).dump());
  nulled["metrics"]["trips.count"] = nullptr;  // and a number into null
  EXPECT_NE(error_of(nulled).find("do not match its checksum"), std::string::npos)
      << error_of(nulled);
}

TEST(RunRecord, RecordOfAnOlderFormatSaysToRunAgain) {
  nlohmann::json j = nlohmann::json::parse(to_json(sample_record()).dump());
  j["format"] = "sitesim-sweep-run/1";
  EXPECT_NE(
      error_of(j).find(
          "unknown record format 'sitesim-sweep-run/1' (this sitesim reads sitesim-sweep-run/2"),
      std::string::npos)
      << error_of(j);
}

TEST(Fingerprint, SeedsThatDifferOnlyInWhereTheyCameFromSaySo) {
  const SweepFingerprint a = sample_record().fingerprint;
  SweepFingerprint b = a;
  b.seed_given = !a.seed_given;
  const std::string why = fingerprint_mismatch(a, "x", b, "y");
  EXPECT_NE(why.find("seed 42 (run.seed of the scenario) vs seed 42 (--seed)"), std::string::npos)
      << why;
}

TEST(Fingerprint, TellsScenarioVersionsSweepsAndSitesimVersionsApart) {
  const SweepFingerprint a = sample_record().fingerprint;
  EXPECT_EQ(fingerprint_mismatch(a, "x", a, "y"), "");
  SweepFingerprint b = a;
  b.scenario_hash = content_hash("y");
  EXPECT_NE(fingerprint_mismatch(a, "x", b, "y").find("different versions of the scenario file"),
            std::string::npos);
  b = a;
  b.sets = {"k=1..3"};
  EXPECT_NE(fingerprint_mismatch(a, "x", b, "y").find("different sweeps"), std::string::npos);
  b = a;
  b.replications = 3;
  EXPECT_NE(fingerprint_mismatch(a, "x", b, "y").find("different sweeps"), std::string::npos);
  b = a;
  b.version = "0.2.0";
  EXPECT_NE(fingerprint_mismatch(a, "x", b, "y").find("different sitesim versions"),
            std::string::npos);
  b = a;
  b.scenario = "elsewhere/a.yaml";  // the same file moved: still the same sweep
  EXPECT_EQ(fingerprint_mismatch(a, "x", b, "y"), "");
}

TEST(ContentHash, IsFnv1a64OfTheBytes) {
  // Published FNV-1a 64 test vectors.
  EXPECT_EQ(content_hash(""), "fnv1a64:cbf29ce484222325");
  EXPECT_EQ(content_hash("a"), "fnv1a64:af63dc4c8601ec8c");
  EXPECT_EQ(content_hash("foobar"), "fnv1a64:85944171f73967e8");
}

}  // namespace
}  // namespace sitesim::cli
