// The ports of SimPy 4's documentation examples (examples/) print exactly
// the trace SimPy prints for the same model (tests/engine/simpy/*.trace).

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "simpy_support.h"

namespace sitesim::examples {
namespace {

std::string read_trace(const std::string& name) {
  const std::string path =
      std::string(SITESIM_SOURCE_DIR) + "/tests/engine/simpy/" + name + ".trace";
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void expect_trace(void (*port)(std::ostream&), const std::string& name) {
  std::ostringstream out;
  port(out);
  const std::string expected = read_trace(name);
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(out.str(), expected);
}

TEST(SimPyExamples, BankRenegeMatchesSimPy) { expect_trace(&bank_renege, "bank_renege"); }
TEST(SimPyExamples, MachineShopMatchesSimPy) { expect_trace(&machine_shop, "machine_shop"); }
TEST(SimPyExamples, CarwashMatchesSimPy) { expect_trace(&carwash, "carwash"); }
TEST(SimPyExamples, GasStationMatchesSimPy) { expect_trace(&gas_station, "gas_station"); }
TEST(SimPyExamples, ProcessCommunicationMatchesSimPy) {
  expect_trace(&process_communication, "process_communication");
}
TEST(SimPyExamples, ConditionsMatchesSimPy) { expect_trace(&conditions, "conditions"); }

}  // namespace
}  // namespace sitesim::examples
