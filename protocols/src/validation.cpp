#include "ulel/protocols/validation.hpp"
#include "ulel/angles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "ulel/protocols/protocol_error.hpp"

namespace ulel::protocols {
namespace {

std::string deg(double rad) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f°", radToDeg(rad));
  return buf;
}
std::string degps(double radps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f°/s", radToDeg(radps));
  return buf;
}
std::string seconds(double s) {
  char buf[48];
  if (s >= 60.0 && s < 1e7)
    std::snprintf(buf, sizeof buf, "%.0f s (%.1f min)", s, s / 60.0);
  else
    std::snprintf(buf, sizeof buf, "%.3g s", s);
  return buf;
}
bool finite(double x) { return std::isfinite(x); }

using Params = std::vector<ErrorParam>;

class Checker {
 public:
  Checker(const model::DeviceConfig& d, const PatientRange& p, const ValidationLimits& l)
      : device_(d), patient_(p), limits_(l) {}

  void add(std::string field, const char* code, Params params, std::string message) {
    issues_.push_back({std::move(field), std::move(message), code, std::move(params)});
  }

  // Checks that angle q of joint i (what = "minimum", "rest pose", ...; quantity its stable key
  // "min", "max", "rest_pose") lies in the device band and the patient range.
  void checkAngle(int i, double q, std::string_view what, const char* quantity, const std::string& field) {
    const std::string j = jointName(i);
    const auto& spec = device_.joints[static_cast<size_t>(i)];
    const double m = limits_.range_margin_rad;
    const std::string margin = deg(m) + " margin)";
    const std::string w(what);
    if (q < spec.q_min_rad + m) {
      add(field, "protocol.range.below_device_limit",
          {{"joint", j},
           {"quantity", std::string(quantity)},
           {"value_rad", q},
           {"limit_rad", spec.q_min_rad + m},
           {"device_limit_rad", spec.q_min_rad},
           {"margin_rad", m}},
          j + ": " + w + " " + deg(q) + " is below the device limit " + deg(spec.q_min_rad + m) + " (" +
              deg(spec.q_min_rad) + " + " + margin);
    }
    if (q > spec.q_max_rad - m) {
      add(field, "protocol.range.above_device_limit",
          {{"joint", j},
           {"quantity", std::string(quantity)},
           {"value_rad", q},
           {"limit_rad", spec.q_max_rad - m},
           {"device_limit_rad", spec.q_max_rad},
           {"margin_rad", m}},
          j + ": " + w + " " + deg(q) + " is above the device limit " + deg(spec.q_max_rad - m) + " (" +
              deg(spec.q_max_rad) + " - " + margin);
    }
    const auto& pr = patient_.joints[static_cast<size_t>(i)];
    if (pr && q < pr->min_rad) {
      add(field, "protocol.range.below_patient_minimum",
          {{"joint", j}, {"quantity", std::string(quantity)}, {"value_rad", q}, {"limit_rad", pr->min_rad}},
          j + ": " + w + " " + deg(q) + " is below the patient's prescribed minimum " + deg(pr->min_rad));
    }
    if (pr && q > pr->max_rad) {
      add(field, "protocol.range.above_patient_maximum",
          {{"joint", j}, {"quantity", std::string(quantity)}, {"value_rad", q}, {"limit_rad", pr->max_rad}},
          j + ": " + w + " " + deg(q) + " is above the patient's prescribed maximum " + deg(pr->max_rad));
    }
  }

  // quantity: "peak_speed", "ramp_in" or "ramp_out" (the ramp's speed limit).
  void checkSpeed(int i, double v, std::string_view what, const char* quantity, const std::string& field) {
    const std::string j = jointName(i);
    const double nominal = device_.joints[static_cast<size_t>(i)].nominal_speed_radps;
    const double cap = limits_.clinical_speed_cap_radps;
    if (v <= std::min(nominal, cap)) return;
    const std::string w(what);
    if (cap <= nominal) {
      add(field, "protocol.speed.above_clinical_cap",
          {{"joint", j}, {"quantity", std::string(quantity)}, {"value_radps", v}, {"limit_radps", cap}},
          j + ": " + w + " " + degps(v) + " exceeds the clinical cap " + degps(cap));
    } else {
      add(field, "protocol.speed.above_device_nominal",
          {{"joint", j}, {"quantity", std::string(quantity)}, {"value_radps", v}, {"limit_radps", nominal}},
          j + ": " + w + " " + degps(v) + " exceeds the device nominal speed " + degps(nominal));
    }
  }

  void checkDevice() {
    if (!finite(limits_.range_margin_rad) || limits_.range_margin_rad < 0.0)
      add("limits.range_margin_rad", "protocol.limits.margin_invalid", {},
          "the range margin must be a finite, non-negative angle");
    if (!finite(limits_.clinical_speed_cap_radps) || limits_.clinical_speed_cap_radps <= 0.0)
      add("limits.clinical_speed_cap_radps", "protocol.limits.speed_cap_invalid", {},
          "the clinical speed cap must be a finite, positive speed");
    for (int i = 0; i < kJoints; ++i) {
      const std::string j = jointName(i);
      const JointRange band = allowedRange(device_, patient_, limits_, i);
      if (!(band.max_rad > band.min_rad)) {
        add("limits." + j, "protocol.range.none_admissible", {{"joint", j}},
            j + ": no admissible range is left (device range minus margin, intersected with the patient's range)");
      }
      const auto& pr = patient_.joints[static_cast<size_t>(i)];
      if (pr && (!finite(pr->min_rad) || !finite(pr->max_rad) || !(pr->max_rad > pr->min_rad))) {
        add("patient." + j, "protocol.patient_range.invalid", {{"joint", j}},
            j + ": the patient's range must have finite bounds with minimum below maximum");
      }
    }
  }

  void checkMotion(int i, const JointMotion& m) {
    const std::string j = jointName(i);
    const std::string f = "joints." + j + ".";
    if (!finite(m.min_rad) || !finite(m.max_rad)) {
      add(f + "min_rad", "protocol.motion.not_finite", {{"joint", j}},
          j + ": minimum and maximum must be finite numbers");
      return;
    }
    if (m.max_rad == m.min_rad) {
      add(f + "max_rad", "protocol.motion.zero_amplitude", {{"joint", j}, {"value_rad", m.min_rad}},
          j + ": amplitude is 0 (minimum = maximum = " + deg(m.min_rad) + ") on a moving joint");
    } else if (m.max_rad < m.min_rad) {
      add(f + "max_rad", "protocol.motion.max_below_min",
          {{"joint", j}, {"max_rad", m.max_rad}, {"min_rad", m.min_rad}},
          j + ": maximum " + deg(m.max_rad) + " is below minimum " + deg(m.min_rad));
    }
    checkAngle(i, m.min_rad, "minimum", "min", f + "min_rad");
    checkAngle(i, m.max_rad, "maximum", "max", f + "max_rad");
    if (m.period_s.has_value() == m.peak_speed_radps.has_value()) {
      add(f + "period_s", "protocol.pace.exactly_one", {{"joint", j}},
          j + ": give exactly one of period_s and peak_speed_radps");
      return;
    }
    if (m.period_s && (!finite(*m.period_s) || *m.period_s <= 0.0)) {
      add(f + "period_s", "protocol.pace.period_invalid", {{"joint", j}, {"value_s", *m.period_s}},
          j + ": period must be a finite, positive duration (got " + std::to_string(*m.period_s) + " s)");
      return;
    }
    if (m.peak_speed_radps && (!finite(*m.peak_speed_radps) || *m.peak_speed_radps <= 0.0)) {
      add(f + "peak_speed_radps", "protocol.pace.peak_speed_invalid", {{"joint", j}},
          j + ": peak speed must be finite and positive");
      return;
    }
    if (m.max_rad > m.min_rad) {
      checkSpeed(i, m.effectivePeakSpeed_radps(), "peak speed", "peak_speed",
                 f + (m.period_s ? "period_s" : "peak_speed_radps"));
      const double period = m.effectivePeriod_s();
      if (!(period <= kMaxPeriod_s)) {
        if (m.period_s) {
          add(f + "period_s", "protocol.pace.period_too_long",
              {{"joint", j}, {"value_s", period}, {"limit_s", kMaxPeriod_s}},
              j + ": period " + seconds(period) + " is longer than the limit of " + seconds(kMaxPeriod_s) +
                  " per cycle");
        } else {
          add(f + "peak_speed_radps", "protocol.pace.peak_speed_too_slow",
              {{"joint", j}, {"value_radps", *m.peak_speed_radps}, {"period_s", period}, {"limit_s", kMaxPeriod_s}},
              j + ": peak speed " + degps(*m.peak_speed_radps) + " is too slow: one cycle would last " +
                  seconds(period) + ", longer than the limit of " + seconds(kMaxPeriod_s));
        }
      }
    }
  }

  // name: "ramp_in" or "ramp_out".
  void checkRamp(const RampLimits& r, const char* name) {
    const std::string n = name;
    if (!finite(r.min_duration_s) || r.min_duration_s < 0.0)
      add(n + ".min_duration_s", "protocol.ramp.min_duration_invalid", {{"ramp", n}},
          n + ": minimum duration must be finite and non-negative");
    else if (r.min_duration_s > kMaxRampMinDuration_s)
      add(n + ".min_duration_s", "protocol.ramp.min_duration_too_long",
          {{"ramp", n}, {"value_s", r.min_duration_s}, {"limit_s", kMaxRampMinDuration_s}},
          n + ": minimum duration " + seconds(r.min_duration_s) + " is longer than the limit of " +
              seconds(kMaxRampMinDuration_s));
    if (!finite(r.max_accel_radps2) || r.max_accel_radps2 <= 0.0)
      add(n + ".max_accel_radps2", "protocol.ramp.accel_invalid", {{"ramp", n}},
          n + ": acceleration limit must be finite and positive");
    else if (r.max_accel_radps2 < kMinRampAccel_radps2)
      add(n + ".max_accel_radps2", "protocol.ramp.accel_too_low",
          {{"ramp", n}, {"value_radps2", r.max_accel_radps2}, {"limit_radps2", kMinRampAccel_radps2}},
          n + ": acceleration limit " + degps(r.max_accel_radps2) + "² is below the slowest allowed " +
              degps(kMinRampAccel_radps2) + "²");
    if (!finite(r.max_speed_radps) || r.max_speed_radps <= 0.0) {
      add(n + ".max_speed_radps", "protocol.ramp.speed_invalid", {{"ramp", n}},
          n + ": speed limit must be finite and positive");
      return;
    }
    if (r.max_speed_radps < kMinRampSpeed_radps)
      add(n + ".max_speed_radps", "protocol.ramp.speed_too_low",
          {{"ramp", n}, {"value_radps", r.max_speed_radps}, {"limit_radps", kMinRampSpeed_radps}},
          n + ": speed limit " + degps(r.max_speed_radps) + " is below the slowest allowed " +
              degps(kMinRampSpeed_radps));
    for (int i = 0; i < kJoints; ++i)
      checkSpeed(i, r.max_speed_radps, n + " speed limit", name, n + ".max_speed_radps");
  }

  // Only once every part is sane: otherwise the other issues already say what is wrong.
  void checkSessionLength(const Prescription& p) {
    const double limit = device_.max_session_s;
    if (!issues_.empty() || !(limit > 0.0)) return;
    const double total = minimumSessionDuration_s(p);
    if (!(total <= limit)) {
      add("repetitions", "protocol.session.too_long", {{"value_s", total}, {"limit_s", limit}},
          "the session would last at least " + seconds(total) +
              ", longer than the device's maximum session length of " + seconds(limit) +
              " (fewer repetitions or sets, shorter periods or rests)");
    }
  }

  std::vector<ValidationIssue> take() { return std::move(issues_); }

 private:
  const model::DeviceConfig& device_;
  const PatientRange& patient_;
  const ValidationLimits& limits_;
  std::vector<ValidationIssue> issues_;
};

void checkOrder(const Prescription& p, Checker& c) {
  if (p.ordering != Ordering::Sequential || p.order.empty()) return;
  std::array<int, kJoints> seen{};
  for (Joint joint : p.order) {
    const int i = static_cast<int>(joint);
    if (i < 0 || i >= kJoints) {
      c.add("order", "protocol.order.unknown_joint", {}, "order names an unknown joint");
      continue;
    }
    const std::string j = jointName(i);
    if (!p.joints[static_cast<size_t>(i)])
      c.add("order", "protocol.order.not_moving", {{"joint", j}}, j + ": listed in order but does not move");
    if (++seen[static_cast<size_t>(i)] == 2)
      c.add("order", "protocol.order.twice", {{"joint", j}}, j + ": listed twice in order");
  }
  for (int i = 0; i < kJoints; ++i) {
    if (p.joints[static_cast<size_t>(i)] && seen[static_cast<size_t>(i)] == 0)
      c.add("order", "protocol.order.missing", {{"joint", std::string(jointName(i))}},
            std::string(jointName(i)) + ": moves but is missing from order");
  }
}
}  // namespace

JointRange allowedRange(const model::DeviceConfig& device, const PatientRange& patient, const ValidationLimits& limits,
                        int i) {
  const auto& spec = device.joints[static_cast<size_t>(i)];
  JointRange r{spec.q_min_rad + limits.range_margin_rad, spec.q_max_rad - limits.range_margin_rad};
  if (const auto& pr = patient.joints[static_cast<size_t>(i)]) {
    r.min_rad = std::max(r.min_rad, pr->min_rad);
    r.max_rad = std::min(r.max_rad, pr->max_rad);
  }
  return r;
}

double allowedSpeed(const model::DeviceConfig& device, const ValidationLimits& limits, int i) {
  return std::min(device.joints[static_cast<size_t>(i)].nominal_speed_radps, limits.clinical_speed_cap_radps);
}

std::vector<ValidationIssue> validate(const Prescription& p, const model::DeviceConfig& device,
                                      const PatientRange& patient, const ValidationLimits& limits) {
  Checker c(device, patient, limits);
  c.checkDevice();
  if (p.id.empty()) c.add("id", "protocol.id.empty", {}, "id must not be empty");
  if (!control::parseController(p.controller)) {
    const std::string valid = control::controllerNameList();
    c.add("controller", "protocol.controller.unknown", {{"name", p.controller}, {"valid", valid}},
          "unknown controller \"" + p.controller + "\" (known: " + valid + ")");
  }
  if (!observe::parseObserver(p.observer)) {
    const std::string valid = observe::observerNameList();
    c.add("observer", "protocol.observer.unknown", {{"name", p.observer}, {"valid", valid}},
          "unknown observer \"" + p.observer + "\" (known: " + valid + ")");
  }
  if (p.repetitions < 1 || p.repetitions > kMaxRepetitions)
    c.add("repetitions", "protocol.repetitions.out_of_range",
          {{"value", std::int64_t{p.repetitions}}, {"max", std::int64_t{kMaxRepetitions}}},
          "repetitions must be between 1 and " + std::to_string(kMaxRepetitions) + " (got " +
              std::to_string(p.repetitions) + ")");
  if (p.sets < 1 || p.sets > kMaxSets)
    c.add("sets", "protocol.sets.out_of_range", {{"value", std::int64_t{p.sets}}, {"max", std::int64_t{kMaxSets}}},
          "sets must be between 1 and " + std::to_string(kMaxSets) + " (got " + std::to_string(p.sets) + ")");
  if (!finite(p.rest_between_sets_s) || p.rest_between_sets_s < 0.0)
    c.add("rest_between_sets_s", "protocol.rest.invalid", {},
          "rest between sets must be a finite, non-negative duration");
  else if (p.rest_between_sets_s > kMaxRestBetweenSets_s)
    c.add("rest_between_sets_s", "protocol.rest.too_long",
          {{"value_s", p.rest_between_sets_s}, {"limit_s", kMaxRestBetweenSets_s}},
          "rest between sets " + seconds(p.rest_between_sets_s) + " is longer than the limit of " +
              seconds(kMaxRestBetweenSets_s));
  if (std::none_of(p.joints.begin(), p.joints.end(), [](const auto& m) { return m.has_value(); }))
    c.add("joints", "protocol.joints.none_moves", {},
          "no joint moves: prescribe at least one of shoulder, elbow, wrist");
  for (int i = 0; i < kJoints; ++i) {
    if (const auto& m = p.joints[static_cast<size_t>(i)]) c.checkMotion(i, *m);
  }
  checkOrder(p, c);
  if (p.progressive) {
    const double f = p.progressive->start_fraction;
    if (!finite(f) || f <= 0.0 || f > 1.0)
      c.add("progressive_range.start_fraction", "protocol.progressive.fraction_invalid", {},
            "progressive range: start fraction must be in (0, 1]");
    if (p.progressive->cycles < 1 || p.progressive->cycles > kMaxProgressiveCycles)
      c.add("progressive_range.cycles", "protocol.progressive.cycles_out_of_range",
            {{"value", std::int64_t{p.progressive->cycles}}, {"max", std::int64_t{kMaxProgressiveCycles}}},
            "progressive range: cycles must be between 1 and " + std::to_string(kMaxProgressiveCycles) + " (got " +
                std::to_string(p.progressive->cycles) + ")");
  }
  for (int i = 0; i < kJoints; ++i) {
    const double q = p.rest_pose_rad[i];
    if (!finite(q)) {
      c.add("rest_pose_rad", "protocol.rest_pose.not_finite", {{"joint", std::string(jointName(i))}},
            std::string(jointName(i)) + ": rest pose must be a finite angle");
      continue;
    }
    c.checkAngle(i, q, "rest pose", "rest_pose", "rest_pose_rad");
  }
  c.checkRamp(p.ramp_in, "ramp_in");
  c.checkRamp(p.ramp_out, "ramp_out");
  c.checkSessionLength(p);
  return c.take();
}

double exerciseDuration_s(const Prescription& p) noexcept {
  double per_set = 0.0;
  for (int i = 0; i < kJoints; ++i) {
    const auto& m = p.joints[static_cast<size_t>(i)];
    if (!m) continue;
    const double joint = static_cast<double>(p.repetitions) * m->effectivePeriod_s();
    if (std::isnan(joint)) return joint;
    per_set = p.ordering == Ordering::Sequential ? per_set + joint : std::max(per_set, joint);
  }
  const double rests = p.sets > 1 ? static_cast<double>(p.sets - 1) * p.rest_between_sets_s : 0.0;
  return static_cast<double>(p.sets) * per_set + rests;
}

double minimumSessionDuration_s(const Prescription& p) noexcept {
  return p.ramp_in.min_duration_s + exerciseDuration_s(p) + p.ramp_out.min_duration_s;
}

void validateOrThrow(const Prescription& p, const model::DeviceConfig& device, const PatientRange& patient,
                     const ValidationLimits& limits) {
  const auto issues = validate(p, device, patient, limits);
  if (issues.empty()) return;
  std::string msg = "protocol \"" + p.id + "\" refused: ";
  std::vector<CodedMessage> details;
  for (size_t k = 0; k < issues.size(); ++k) {
    msg += (k ? "; " : "") + issues[k].message;
    details.push_back({issues[k].code, issues[k].params, issues[k].message});
  }
  throw ProtocolError("protocol.refused", {{"protocol", p.id}}, msg, std::move(details));
}

}  // namespace ulel::protocols
