#include "ulel/experiments/thesis_e2.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "ulel/model/nominal_model.hpp"
#include "ulel/sim/closed_loop.hpp"
#include "ulel/sim/human_arm.hpp"
#include "ulel/trajectory/thesis_trajectories.hpp"

namespace ulel::experiments {

ThesisE2Row thesisTable41(E2Subject subject) noexcept {
  ThesisE2Row r;
  r.subject = subject;
  switch (subject) {
    case E2Subject::None:
      r.label = "without subject";
      r.thesis_rte_percent = Vec3(0.72, 1.25, 4.64);
      r.thesis_mcv_Nm = Vec3(26.66, 9.76, 1.17);
      break;
    case E2Subject::A:
      r.label = "subject A";
      r.thesis_rte_percent = Vec3(0.84, 1.48, 5.59);
      r.thesis_mcv_Nm = Vec3(32.47, 9.94, 1.21);
      break;
    case E2Subject::B:
      r.label = "subject B";
      r.thesis_rte_percent = Vec3(0.76, 1.36, 5.87);
      r.thesis_mcv_Nm = Vec3(33.79, 11.0, 1.25);
      break;
  }
  return r;
}

ThesisE2Row runThesisE2Trial(E2Subject subject, const ThesisE2Options& options) {
  if (!(options.duration_s > 0.0) || !(options.metrics_to_s > options.metrics_from_s))
    throw std::invalid_argument("ThesisE2Options: duration_s must be positive and metrics_to_s > metrics_from_s");
  sim::PlantConfig pc = options.plant;
  switch (subject) {
    case E2Subject::None:
      pc.arm.reset();
      break;
    case E2Subject::A:
      pc.arm = sim::HumanArmConfig::subjectA();
      break;
    case E2Subject::B:
      pc.arm = sim::HumanArmConfig::subjectB();
      break;
  }
  model::DeviceConfig device = pc.device;
  device.nominal_model_includes_reflected_inertia = options.nominal_model_includes_reflected_inertia;
  control::AitsmcController controller(model::NominalModel::fromDevice(device), options.gains);

  sim::Plant plant(pc);
  const Vec3 q0(0.0, std::numbers::pi / 2.0, 0.0);
  plant.reset(q0, Vec3::Zero());
  controller.reset(q0);
  const trajectory::Thesis429Trajectory reference;
  sim::ClosedLoopOptions lo;
  lo.duration_s = options.duration_s;
  lo.metrics_from_s = options.metrics_from_s;
  lo.metrics_to_s = options.metrics_to_s;
  lo.on_cycle = options.on_cycle;
  const sim::ClosedLoopResult res = sim::runClosedLoop(plant, controller, reference, nullptr, lo);

  ThesisE2Row row = thesisTable41(subject);
  row.rte_percent = res.tracking.rte_percent;
  row.mcv_Nm = res.tracking.mcv_Nm;
  row.max_abs_error_rad = res.tracking.max_abs_error_rad;
  row.a_hat_final = controller.adaptiveBounds();
  row.cycles = res.cycles;
  return row;
}

ThesisE2Result runThesisE2(const ThesisE2Options& options) {
  ThesisE2Result out;
  out.rows[0] = runThesisE2Trial(E2Subject::None, options);
  out.rows[1] = runThesisE2Trial(E2Subject::A, options);
  out.rows[2] = runThesisE2Trial(E2Subject::B, options);
  for (int i = 0; i < kJoints; ++i)
    out.nominal_torque_Nm[i] = options.plant.device.joints[static_cast<std::size_t>(i)].nominal_torque_Nm;
  return out;
}

}  // namespace ulel::experiments
