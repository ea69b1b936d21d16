// `ulel simulate`: JSON keys, determinism, the metrics window and bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_ulel.hpp"

namespace {
using ulel::test::runUlel;

nlohmann::json simulateJson(const std::vector<std::string>& extra) {
  std::vector<std::string> args{"simulate", "--duration", "12", "--trajectory", "thesis-4.29", "--json"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = runUlel(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

TEST(CliSimulate, PdBaselineTracksThesisTrajectoryWithinDegrees) {
  const auto j = simulateJson({"--controller", "pd", "--subject", "A", "--metrics-from", "5"});
  for (const char* key : {"rte_percent", "mcv_Nm", "max_abs_error_rad"}) {
    ASSERT_TRUE(j.contains(key)) << key;
    ASSERT_EQ(j[key].size(), 3u) << key;
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(j["rte_percent"][i].get<double>(), 0.0);
    EXPECT_LT(j["max_abs_error_rad"][i].get<double>(), 0.05);  // under 3 degrees
    EXPECT_GT(j["mcv_Nm"][i].get<double>(), 0.0);
  }
  EXPECT_EQ(j["cycles"].get<double>(), 12000.0);
}

TEST(CliSimulate, SameSeedSameFiguresAndSubjectChangesTorque) {
  const auto a = simulateJson({"--subject", "A", "--seed", "7", "--snr-db", "40"});
  const auto b = simulateJson({"--subject", "A", "--seed", "7", "--snr-db", "40"});
  EXPECT_EQ(a["rte_percent"], b["rte_percent"]);
  EXPECT_EQ(a["mcv_Nm"], b["mcv_Nm"]);
  const auto none = simulateJson({"--subject", "none"});
  // The arm's weight costs shoulder torque.
  EXPECT_GT(a["mcv_Nm"][0].get<double>(), none["mcv_Nm"][0].get<double>() + 1.0);
}

TEST(CliSimulate, SmMomentumObserversAndTheFortyDecibelLoop) {
  // Without added noise: the device's default observer, against the plant's true tau_h.
  const auto clean = simulateJson({"--controller", "aitsmc", "--subject", "B", "--external", "thesis-5.18",
                                   "--observer", "sm-momentum", "--duration", "20"});
  EXPECT_EQ(clean["observer"], "sm-momentum");
  for (int i = 0; i < 2; ++i) EXPECT_LT(clean["tau_h_rms_error_Nm"][i].get<double>(), 0.03) << i;  // of 3 / 2 N·m
  // At 40 dB the EKF-velocity cascade holds the loop where the encoder velocity does not.
  const auto noisy = simulateJson({"--controller", "aitsmc", "--subject", "B", "--external", "thesis-5.18", "--snr-db",
                                   "40", "--observer", "ekf-sm-momentum", "--observer-velocity", "--duration", "30"});
  const auto raw = simulateJson({"--controller", "aitsmc", "--subject", "B", "--external", "thesis-5.18", "--snr-db",
                                 "40", "--observer", "sm-momentum", "--duration", "30"});
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(noisy["rte_percent"][i].get<double>(), 0.3 * raw["rte_percent"][i].get<double>()) << i;
    EXPECT_TRUE(noisy["tau_h_rms_error_Nm"][i].is_number()) << i;
  }
  EXPECT_LT(noisy["rte_percent"][1].get<double>(), 1.36);  // Table 4.1, subject B
}

TEST(CliSimulate, RefusesBadInputWithClearMessages) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"simulate", "--subject", "C"}, "--subject"},
      {{"simulate", "--subject", "1.8"}, "--subject"},
      {{"simulate", "--duration", "-1"}, "--duration"},
      {{"simulate", "--controller", "magic"}, "--controller: unknown controller \"magic\" (known: "},
      {{"simulate", "--trajectory", "circle"}, "unknown trajectory 'circle'"},
      {{"simulate", "--duration", "5", "--metrics-from", "6"}, "metrics window"},
      {{"simulate", "--observer", "kalman"},
       "--observer: unknown observer \"kalman\" (known: sm-momentum, ekf-sm-momentum"},
  };
  for (const auto& [args, needle] : cases) {
    const auto r = runUlel(args);
    EXPECT_EQ(r.exit_code, 2) << needle;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  }
}

}  // namespace
