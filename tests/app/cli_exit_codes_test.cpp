// Every refusal of the CLI exits with 2 and a message that names the problem, without SQL
// or library text (README, "Exit codes").
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "cli_fixture.hpp"

namespace ulel::test {
namespace {
using ::testing::HasSubstr;

using CliExitCodes = CliFixture;

TEST_F(CliExitCodes, AnUnknownOptionExitsWith2AndNamesIt) {
  addPatient("P-1");
  const auto r = ulel({"patient", "list", "--colour"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("Unknown option 'colour'"));
  const auto s = ulel({"session", "run", "--patient", "P-1", "--protocol", "x", "--fast"});
  EXPECT_EQ(s.exit_code, 2) << s.err;
  EXPECT_THAT(s.err, HasSubstr("Unknown option 'fast'"));
}

TEST_F(CliExitCodes, AValueGivenToAFlagExitsWith2) {
  addPatient("P-1");
  const auto r = ulel({"session", "run", "--patient", "P-1", "--protocol", "x", "--realtime=yes"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("--realtime"));
}

TEST_F(CliExitCodes, HelpStillExitsWith0) {
  const auto r = runUlel({"session", "run", "--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("--realtime"));
  // The usage line names the command typed, not the executable's build path.
  EXPECT_THAT(r.out, testing::StartsWith("Usage: ulel session run [options]")) << r.out;
}

// The verb dispatch of every subcommand with verbs: none or an unknown one is a usage error
// naming it, --help / -h print the usage to stdout and exit with 0.
TEST_F(CliExitCodes, EachSubcommandRefusesAMissingOrUnknownVerbAndPrintsItsUsageOnHelp) {
  const std::vector<std::pair<std::string, std::string>> commands = {
      {"audit", "usage: ulel audit list|export|verify [options]"},
      {"therapist", "usage: ulel therapist add|list|disable|enable|passwd|policy [options]"},
      {"patient", "usage: ulel patient add|edit|archive|restore|list|show [options] (see 'ulel patient add --help')"},
      {"protocol", "usage: ulel protocol add|list|show|export|import [options]"},
      {"session", "usage: ulel session run|note [options] (see 'ulel session run --help')"},
      {"clinic", "usage: ulel clinic show|set [options]"}};
  for (const auto& [command, usage] : commands) {
    const auto none = runUlel({command});
    EXPECT_EQ(none.exit_code, 2) << command << ": " << none.err;
    EXPECT_THAT(none.err, HasSubstr("ulel " + command + ": " + usage + "\n"));
    const auto unknown = runUlel({command, "frobnicate"});
    EXPECT_EQ(unknown.exit_code, 2) << command << ": " << unknown.err;
    EXPECT_THAT(unknown.err,
                HasSubstr("ulel " + command + ": unknown " + command + " command 'frobnicate'; " + usage + "\n"));
    for (const char* help : {"--help", "-h"}) {
      const auto r = runUlel({command, help});
      EXPECT_EQ(r.exit_code, 0) << command << " " << help << ": " << r.err;
      EXPECT_EQ(r.out, usage + "\n") << command << " " << help;
    }
  }
}

TEST_F(CliExitCodes, AProtocolWithAnOverflowingNumberNamesTheFileAndTheProblem) {
  const std::string file = path("overflow.json");
  std::string doc = read(example("elbow-gentle-cpm.json"));
  const auto at = doc.find("\"period_s\": ");
  ASSERT_NE(at, std::string::npos);
  doc.replace(at, std::string("\"period_s\": 12").size(), "\"period_s\": 1e999");
  write(file, doc);
  const auto r = ulel({"protocol", "import", file});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(file));
  EXPECT_THAT(r.err, HasSubstr("number overflow parsing '1e999'"));
  EXPECT_FALSE(looksRaw(r.err)) << r.err;
}

TEST_F(CliExitCodes, APatientTheSimulatorCannotModelIsRefusedBeforeTheSession) {
  importExample("elbow-gentle-cpm.json");
  addPatient("TINY", "0.5", "20");  // patient add accepts (0, 3] m
  const auto r = ulel({"session", "run", "--patient", "TINY", "--protocol", "elbow-gentle-cpm"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("outside what the simulated arm models (height 1.0 to 2.5 m"));
  const auto rep = ulel({"report", "--patient", "TINY", "--json"});
  EXPECT_THAT(rep.out, HasSubstr("\"sessions\": [\n    ]")) << rep.out;  // nothing stored
}

TEST_F(CliExitCodes, AStartPoseOnOrBeyondTheLimitSwitchesIsRefused) {
  importExample("elbow-gentle-cpm.json");
  addPatient("P-1");
  for (const char* pose : {"0,5,0", "0,10,0", "95,30,0"}) {  // elbow switch at 10°, shoulder at 90°
    const auto r = ulel({"session", "run", "--patient", "P-1", "--protocol", "elbow-gentle-cpm", "--start-pose", pose});
    EXPECT_EQ(r.exit_code, 2) << pose << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr("start pose")) << pose;
    EXPECT_FALSE(looksRaw(r.err)) << r.err;
  }
}

TEST_F(CliExitCodes, AReadOnlyDatabaseIsNamedAsSuchForACommandThatWrites) {
  addPatient("P-1");
  ASSERT_EQ(chmod(db_.c_str(), 0444), 0);
  const std::string before = read(db_);
  const auto r = ulel({"patient", "add", "--id", "P-2", "--name", "Second"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("is read-only"));
  EXPECT_FALSE(looksRaw(r.err)) << r.err;
  EXPECT_EQ(read(db_), before);
  const auto list = ulel({"patient", "list"});  // reading it is fine
  EXPECT_EQ(list.exit_code, 0) << list.err;
  EXPECT_THAT(list.out, HasSubstr("P-1"));
}

TEST_F(CliExitCodes, AProtocolLongerThanTheMaximumSessionIsRefused) {
  const auto r = ulel({"protocol", "add", "--id", "endless", "--name", "Endless", "--joint", "elbow:30:80:8",
                       "--repetitions", "1000", "--sets", "100", "--rest", "600"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("maximum session length of 3600 s"));
  const auto slow = ulel({"protocol", "add", "--id", "slow", "--name", "Slow", "--joint", "elbow:30:80:1e300"});
  EXPECT_EQ(slow.exit_code, 2) << slow.err;
  EXPECT_THAT(slow.err, HasSubstr("longer than the limit of 300 s"));
}

TEST_F(CliExitCodes, TheDeviceConfigsMaximumSessionLengthIsCheckedWhenTheSessionIsPlanned) {
  importExample("elbow-gentle-cpm.json");  // about 5 min
  addPatient("P-1");
  const std::string config = path("short.json");
  write(config, R"({"format": "ulel-device-config", "version": 1, "max_session_s": 120})");
  const auto r = ulel({"session", "run", "--patient", "P-1", "--protocol", "elbow-gentle-cpm", "--config", config});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("longer than the device's maximum session length of 120 s"));
}

/// Runs ulel with its address space capped: the old unbounded read of /dev/zero ends in a
/// failed allocation instead of taking the machine's memory. Not under AddressSanitizer, whose
/// shadow memory alone reserves terabytes of address space (the capped process could not start).
ProcessResult runCapped(const CliFixture& f, std::vector<std::string> args) {
#if defined(__SANITIZE_ADDRESS__)
  return f.ulelPublic(std::move(args));
#else
  rlimit old{};
  getrlimit(RLIMIT_AS, &old);
  rlimit capped = old;
  capped.rlim_cur = std::min<rlim_t>(old.rlim_cur, rlim_t{4} << 30);
  setrlimit(RLIMIT_AS, &capped);
  const ProcessResult r = f.ulelPublic(std::move(args));
  setrlimit(RLIMIT_AS, &old);
  return r;
#endif
}

TEST_F(CliExitCodes, ImportRefusesDevZeroAndOversizedFilesBeforeReadingThem) {
  const auto zero = runCapped(*this, {"protocol", "import", "/dev/zero"});
  EXPECT_EQ(zero.exit_code, 2) << zero.err;
  EXPECT_THAT(zero.err, HasSubstr("'/dev/zero' is a character device, not a regular file"));
  const std::string big = path("big.json");
  write(big, read(example("elbow-gentle-cpm.json")) + std::string(2 << 20, ' '));
  const auto r = ulel({"protocol", "import", big});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("larger than the limit of 1 MB"));
  EXPECT_FALSE(std::filesystem::exists(db_));  // refused before the database was even opened
}

TEST_F(CliExitCodes, ExportNeverReplacesAFifoASymlinkOrAReadOnlyFileAndKeepsTheMode) {
  importExample("elbow-gentle-cpm.json");
  const std::string fifo = path("fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const std::string target = path("target.json");
  write(target, "precious");
  const std::string link = path("link.json");
  ASSERT_EQ(symlink(target.c_str(), link.c_str()), 0);
  const std::string ro = path("ro.json");
  write(ro, "keep");
  ASSERT_EQ(chmod(ro.c_str(), 0444), 0);
  struct stat st {};
  for (const std::string& out : {fifo, link, ro}) {
    const auto r = ulel({"protocol", "export", "--id", "elbow-gentle-cpm", "--out", out});
    EXPECT_EQ(r.exit_code, 2) << out << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr("not replaced")) << out;
  }
  ASSERT_EQ(lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  ASSERT_EQ(lstat(link.c_str(), &st), 0);
  EXPECT_TRUE(S_ISLNK(st.st_mode));
  EXPECT_EQ(read(target), "precious");
  ASSERT_EQ(stat(ro.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0444u);
  EXPECT_EQ(read(ro), "keep");

  const std::string mine = path("mine.json");
  write(mine, "old");
  ASSERT_EQ(chmod(mine.c_str(), 0600), 0);
  const auto ok = ulel({"protocol", "export", "--id", "elbow-gentle-cpm", "--out", mine});
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  ASSERT_EQ(stat(mine.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  EXPECT_THAT(read(mine), HasSubstr("\"id\": \"elbow-gentle-cpm\""));
}

}  // namespace
}  // namespace ulel::test
