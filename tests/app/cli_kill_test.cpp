// A real `ulel session run --realtime` process killed with SIGKILL mid-session keeps every
// sample up to its last commit, and the next start marks the session interrupted.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <thread>

#include "run_ulel.hpp"

namespace {
using nlohmann::json;
using ulel::test::runUlel;

TEST(CliKill, SessionKilledWithSigkillIsMarkedInterruptedAndKeepsItsSamples) {
  char tmpl[] = "/tmp/ulel_kill_XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  const std::string db = dir + "/clinic.db";
  ASSERT_EQ(runUlel({"patient", "add", "--db", db, "--id", "K-1", "--name", "Kill", "--height", "1.7", "--mass", "70"})
                .exit_code,
            0);
  ASSERT_EQ(runUlel({"protocol", "add", "--db", db, "--id", "long", "--name", "Long", "--joint", "elbow:30:80:8",
                     "--repetitions", "20"})
                .exit_code,
            0);
  const int pid =
      ulel::test::spawnUlel({"session", "run", "--db", db, "--patient", "K-1", "--protocol", "long", "--realtime"});
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));  // well into the session (it lasts minutes)
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status));

  const auto r = runUlel({"report", "--db", db, "--patient", "K-1", "--json"});  // the next start
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("marked interrupted"), std::string::npos) << r.err;
  const auto rep = json::parse(r.out);
  ASSERT_EQ(rep["sessions"].size(), 1u);
  const auto& s = rep["sessions"][0];
  EXPECT_EQ(s["status"], "interrupted");
  // 100 Hz storage, commits at least every 200 ms of session time: after 2.5 s of wall
  // time some seconds of samples are durable, and never more than were produced.
  EXPECT_GT(s["samples"].get<long>(), 20);
  EXPECT_LT(s["samples"].get<long>(), 2600 / 10 + 1);
  std::system(("rm -rf " + dir).c_str());
}

}  // namespace
