// `ulel drives simulate`: bad options exit 2 with the option and the reason named, before any CAN socket
// is opened (so these run without AF_CAN). The simulator itself is tested on vcan (VcanDrivesProcess*).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "run_ulel.hpp"

namespace {
using ulel::test::runUlel;

void expectUsage(const std::vector<std::string>& extra, const std::string& message) {
  std::vector<std::string> args{"drives", "simulate", "--interface", "vcan0"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = runUlel(args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
}

TEST(CliDrives, BadProfileSubjectSpasticityAndFailuresAreNamed) {
  expectUsage({"--profile", "epos3"}, "--profile: 'epos3' is neither epos4 nor epos2");
  expectUsage({"--profile", "epos2,epos4"}, "--profile: expected epos4, epos2 or three of them");
  expectUsage({"--subject", "Z"}, "--subject:");
  expectUsage({"--spasticity", "2"}, "--spasticity needs a simulated arm");
  expectUsage({"--subject", "A", "--spasticity", "-1"}, "--spasticity must be a positive gain");
  expectUsage({"--fail", "1:melt"}, "--fail: unknown failure 'melt'");
  expectUsage({"--fail", "1:fault:9"}, "--fail: failure node 9 is not one of the simulated drives");
  expectUsage({"--fail", "soon:fault"}, "--fail: failure time 'soon'");
}

}  // namespace
