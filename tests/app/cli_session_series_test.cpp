// A whole session run by `ulel session run` in lockstep on the simulated plant, stored
// losslessly: the per-joint results in the database equal the metrics recomputed here,
// independently, from the recorded time series (Table 4.1 definitions over the exercise phase).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "run_ulel.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/sample_reader.hpp"
#include "ulel/database/sessions.hpp"

namespace {
using nlohmann::json;
using ulel::test::runUlel;

TEST(CliSessionSeries, StoredResultsEqualMetricsRecomputedFromTheRecordedSeries) {
  char tmpl[] = "/tmp/ulel_series_XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  const std::string db = dir + "/clinic.db";
  ASSERT_EQ(
      runUlel({"patient", "add", "--db", db, "--id", "S-1", "--name", "Series", "--height", "1.69", "--mass", "70"})
          .exit_code,
      0);
  ASSERT_EQ(runUlel({"protocol", "add", "--db", db, "--id", "two-joints", "--name", "Two joints", "--joint",
                     "shoulder:20:50:8", "--joint", "elbow:30:80:6", "--order", "simultaneous", "--repetitions", "2",
                     "--observer", "smo"})
                .exit_code,
            0);
  const auto r = runUlel({"session", "run", "--db", db, "--patient", "S-1", "--protocol", "two-joints", "--backend",
                          "sim", "--lossless", "--float64", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto out = json::parse(r.out);

  ulel::database::Database handle(db);
  const auto id = out["id"].get<std::int64_t>();
  const auto record = ulel::database::SessionRepository(handle).get(id);
  const auto samples = ulel::database::readSessionSamples(handle, id);
  ASSERT_EQ(static_cast<std::int64_t>(samples.size()), record.samples_stored);
  EXPECT_EQ(samples.size(), record.samples_produced.value_or(0));  // lossless: every cycle stored

  double e2[3] = {0, 0, 0}, q2[3] = {0, 0, 0}, mcv[3] = {0, 0, 0}, h2[3] = {0, 0, 0}, hpk[3] = {0, 0, 0};
  long n = 0;
  for (const auto& s : samples) {
    if (s.phase != ulel::session::Phase::Exercise) continue;
    ++n;
    for (int j = 0; j < 3; ++j) {
      const double e = s.qd_rad[static_cast<size_t>(j)] - s.q_rad[static_cast<size_t>(j)];
      e2[j] += e * e;
      q2[j] += s.q_rad[static_cast<size_t>(j)] * s.q_rad[static_cast<size_t>(j)];
      mcv[j] = std::max(mcv[j], std::abs(s.u_Nm[static_cast<size_t>(j)]));
      h2[j] += s.tau_h_hat_Nm[static_cast<size_t>(j)] * s.tau_h_hat_Nm[static_cast<size_t>(j)];
      hpk[j] = std::max(hpk[j], std::abs(s.tau_h_hat_Nm[static_cast<size_t>(j)]));
    }
  }
  ASSERT_GT(n, 10000);
  for (int j = 0; j < 2; ++j) {  // the moving joints (the wrist rests at 0 rad, where RTE is undefined)
    const auto& jr = record.joints[static_cast<size_t>(j)];
    ASSERT_TRUE(jr.rte_percent.has_value()) << j;
    EXPECT_NEAR(*jr.rte_percent, 100.0 * std::sqrt(e2[j]) / std::sqrt(q2[j]), 1e-6 * *jr.rte_percent) << j;
    EXPECT_NEAR(*jr.mcv_Nm, mcv[j], 1e-9) << j;
    EXPECT_NEAR(*jr.tau_h_rms_Nm, std::sqrt(h2[j] / static_cast<double>(n)), 1e-6) << j;
    EXPECT_NEAR(*jr.tau_h_peak_Nm, hpk[j], 1e-9) << j;
    EXPECT_LT(*jr.rte_percent, 2.0) << j;  // and the tracking itself is good
  }
  std::system(("rm -rf " + dir).c_str());
}

}  // namespace
