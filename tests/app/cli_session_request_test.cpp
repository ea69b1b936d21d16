// `ulel session run` refused by the session service: the service names the field of the request in the
// domain's words (session/session_request_error.hpp), the command line prints the option that sets it
// (cli/session_field_flags.hpp), exit code 2, nothing stored.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace ulel::test {
namespace {
using ::testing::HasSubstr;
using ::testing::Not;

class CliSessionRequest : public CliFixture {
 protected:
  void SetUp() override {
    CliFixture::SetUp();
    importExample("elbow-gentle-cpm.json");
    addPatient("P-1");
  }
  ProcessResult run(const std::vector<std::string>& extra) const {
    std::vector<std::string> args{"session", "run", "--patient", "P-1", "--protocol", "elbow-gentle-cpm"};
    args.insert(args.end(), extra.begin(), extra.end());
    return ulel(args);
  }
  void expectRefused(const std::vector<std::string>& extra, const std::string& message) const {
    const auto r = run(extra);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr(message));
    EXPECT_FALSE(looksRaw(r.err)) << r.err;
  }
};

TEST_F(CliSessionRequest, EachRefusalNamesTheOptionOfItsField) {
  expectRefused({"--subject", "A", "--spasticity", "-1"},
                "ulel session: --spasticity: the spasticity gain must be positive (N·m·s/rad)");
  expectRefused({"--subject", "none", "--spasticity", "2"},
                "ulel session: --spasticity: the spasticity gain needs a "
                "simulated arm");
  expectRefused({"--subject", "Z"}, "ulel session: --subject: the simulated arm: ");
  expectRefused({"--subject", "none", "--spasm", "30:elbow:4"}, "ulel session: --spasm: spasms need a simulated arm");
  expectRefused({"--start-pose", "0,5,0"}, "ulel session: --start-pose: the arm's start pose: ");
  expectRefused({"--backend", "canopen", "--period-ms", "3"},
                "ulel session: --period-ms: the control period must be 1, 2, 5 or 10 ms");
  expectRefused({"--backend", "canopen", "--interface", ""},
                "ulel session: --interface: the CAN interface must be named");
  const auto unknown = ulel({"session", "run", "--patient", "P-404", "--protocol", "elbow-gentle-cpm"});
  EXPECT_EQ(unknown.exit_code, 2) << unknown.err;
  EXPECT_THAT(unknown.err, HasSubstr("ulel session: --patient: no patient with identifier 'P-404'"));
  const auto missing = ulel({"session", "run", "--patient", "P-1", "--protocol", "nope"});
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  EXPECT_THAT(missing.err, HasSubstr("ulel session: --protocol: "));
  const auto report = ulel({"report", "--patient", "P-1", "--json"});
  EXPECT_THAT(report.out, HasSubstr("\"sessions\": [\n    ]")) << report.out;  // nothing stored
}

TEST_F(CliSessionRequest, TheServiceTextNamesNoOption) {
  // The message after the option is the service's: it names the gain, not a flag.
  const auto r = run({"--subject", "A", "--spasticity", "-1"});
  ASSERT_EQ(r.exit_code, 2) << r.err;
  const std::string after_flag = r.err.substr(r.err.find("--spasticity: ") + 14);
  EXPECT_THAT(after_flag, Not(HasSubstr("--"))) << r.err;
}

}  // namespace
}  // namespace ulel::test
