// Experiment E2 (thesis Table 4.1) on sim::Plant: the acceptance checks of the AITSMC
// reproduction, and the model card's wrist-stability note on the full simulated plant.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ulel/experiments/thesis_e2.hpp"
#include "ulel/model/device_config.hpp"

namespace {
using namespace ulel;
using experiments::E2Subject;

void printRows(const experiments::ThesisE2Result& r, const char* title) {
  std::printf("%s\n%-16s %5s %10s %10s %10s %10s\n", title, "trial", "joint", "RTE %", "thesis", "MCV N·m", "thesis");
  for (const auto& row : r.rows)
    for (int i = 0; i < kJoints; ++i)
      std::printf("%-16s %5d %10.3f %10.2f %10.2f %10.2f\n", i == 0 ? row.label : "", i + 1, row.rte_percent[i],
                  row.thesis_rte_percent[i], row.mcv_Nm[i], row.thesis_mcv_Nm[i]);
  for (const auto& row : r.rows)
    std::printf("A_hat final (%s): %s\n", row.label, [&] {
      static char b[160];
      const auto& a = row.a_hat_final;
      std::snprintf(b, sizeof b, "%.4f %.4f %.4f %.4f %.4f %.4f %.4f", a[0], a[1], a[2], a[3], a[4], a[5], a[6]);
      return b;
    }());
}

TEST(AitsmcThesisE2, TableValuesAreTheThesisOnes) {
  const auto a = experiments::thesisTable41(E2Subject::A);
  EXPECT_EQ(a.thesis_rte_percent, Vec3(0.84, 1.48, 5.59));
  EXPECT_EQ(a.thesis_mcv_Nm, Vec3(32.47, 9.94, 1.21));
  EXPECT_EQ(experiments::thesisTable41(E2Subject::None).thesis_rte_percent, Vec3(0.72, 1.25, 4.64));
  EXPECT_EQ(experiments::thesisTable41(E2Subject::B).thesis_mcv_Nm, Vec3(33.79, 11.0, 1.25));
}

TEST(AitsmcThesisE2, RteAtOrBelowTable41AndMcvWithinNominalTorques) {
  const auto result = experiments::runThesisE2();
  printRows(result, "E2 (Table 4.1), thesis gains, chi_nom model, plant with Ia, friction, encoders, no noise");
  const Vec3 nominal(85.08, 23.9, 6.72);  // Table 2.1
  EXPECT_EQ(result.nominal_torque_Nm, nominal);
  for (const auto& row : result.rows) {
    EXPECT_EQ(row.cycles, 60000) << row.label;
    for (int i = 0; i < kJoints; ++i) {
      EXPECT_LE(row.rte_percent[i], row.thesis_rte_percent[i]) << row.label << " joint " << i + 1;
      EXPECT_LE(row.mcv_Nm[i], nominal[i]) << row.label << " joint " << i + 1;
      EXPECT_GT(row.mcv_Nm[i], 0.0);
    }
  }
}

TEST(AitsmcThesisE2, ModelWithReflectedInertiaAndRetunedWristGainAlsoMeetsTable41) {
  experiments::ThesisE2Options o;
  o.nominal_model_includes_reflected_inertia = true;
  o.gains = control::AitsmcGains::withReflectedInertiaModel();
  const auto result = experiments::runThesisE2(o);
  printRows(result, "E2 variant: nominal model with Ia, lambda_3 = 300");
  for (const auto& row : result.rows)
    for (int i = 0; i < kJoints; ++i) {
      EXPECT_LE(row.rte_percent[i], row.thesis_rte_percent[i]) << row.label << " joint " << i + 1;
      EXPECT_LE(row.mcv_Nm[i], result.nominal_torque_Nm[i]) << row.label << " joint " << i + 1;
    }
}

TEST(AitsmcThesisE2, WristLoopFailsOnAPlantWithoutReflectedInertia) {
  // Model card note: with lambda_3 = 3000 at h = 1 ms the wrist is stable only because
  // the real wrist inertia (ZZ3 + Ia3 = 0.032) dwarfs ZZ3 = 0.0026. On a plant without
  // Ia, lambda_3 h M_N33/M_33 = 3 > 2.
  // (a) The full plant (saturation, lag, delay, encoders) minus Ia: the wrist ends in a
  // saturated limit cycle (RTE far above 100 %) and A_hat grows without bound, since
  // |s| never re-enters the boundary layer; the commanded torque explodes.
  experiments::ThesisE2Options full;
  full.plant.include_reflected_inertia = false;
  const auto sat = experiments::runThesisE2Trial(E2Subject::None, full);
  std::printf("plant without Ia, saturating: RTE %.3g %.3g %.3g %%, A_hat_1 %.3g, max |u_3| %.3g N·m\n",
              sat.rte_percent[0], sat.rte_percent[1], sat.rte_percent[2], sat.a_hat_final[0], sat.mcv_Nm[2]);
  EXPECT_GT(sat.rte_percent[2], 100.0);
  EXPECT_GT(sat.a_hat_final[0], 1000.0);  // vs < 1 with Ia (the stable E2 run)
  EXPECT_GT(sat.mcv_Nm[2], 2.0 * 6.72);   // command far beyond the peak torque
  // (b) Ideal plant without Ia (no saturation, lag, delay, quantization): the state diverges.
  experiments::ThesisE2Options o;
  o.plant.include_reflected_inertia = false;
  o.plant.saturate_torque = false;
  o.plant.command_delay = false;
  o.plant.current_loop_time_constant_s = 0.0;
  o.plant.encoder_counts_per_rev = 0.0;
  o.plant.velocity_filter_cutoff_hz = 0.0;
  const auto row = experiments::runThesisE2Trial(E2Subject::None, o);
  std::printf("plant without Ia: wrist RTE %.3g %%, MCV %.3g N·m\n", row.rte_percent[2], row.mcv_Nm[2]);
  EXPECT_FALSE(row.rte_percent[2] < 100.0) << "wrist RTE " << row.rte_percent[2];  // diverged to inf/NaN
  // Same plant, wrist gain brought under the bound (lambda_3 h = 0.3): tracks.
  o.gains.lambda[2] = 300.0;
  const auto ok = experiments::runThesisE2Trial(E2Subject::None, o);
  EXPECT_LT(ok.rte_percent[2], 4.64);
}

}  // namespace
