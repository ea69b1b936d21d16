#include "ulel/sim/spasm_injection.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "ulel/joints.hpp"

namespace ulel::sim {
namespace {

constexpr const char* kForm = "expected AT_S:JOINT:TORQUE_NM[:DURATION_S], e.g. 12.5:elbow:4:1";

double number(const std::string& field, const std::string& whole, const char* what) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(field, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (field.empty() || used != field.size() || !std::isfinite(v))
    throw std::invalid_argument("spasm \"" + whole + "\": " + what + " \"" + field + "\" is not a number (" + kForm +
                                ")");
  return v;
}

}  // namespace

std::optional<std::string> SpasmSchedule::problem() const {
  if (count < 0 || count > kMaxSpasms) return "count must lie in [0, 8]";
  for (int i = 0; i < count; ++i) {
    const SpasmInjection& s = spasms[static_cast<std::size_t>(i)];
    const std::string p = "spasms[" + std::to_string(i) + "]: ";
    if (s.joint < 0 || s.joint >= kJoints) return p + "joint must be 0, 1 or 2";
    if (!(std::isfinite(s.start_s) && s.start_s >= 0.0)) return p + "start_s must be finite and >= 0";
    if (!(std::isfinite(s.torque_Nm) && s.torque_Nm > 0.0)) return p + "torque_Nm must be finite and positive";
    if (!(std::isfinite(s.duration_s) && s.duration_s > 0.0)) return p + "duration_s must be finite and positive";
  }
  return std::nullopt;
}

void SpasmSchedule::add(const SpasmInjection& spasm) {
  if (count >= kMaxSpasms) throw std::invalid_argument("at most 8 spasms can be scheduled");
  SpasmSchedule probe;
  probe.spasms[0] = spasm;
  probe.count = 1;
  if (auto p = probe.problem()) throw std::invalid_argument(p->substr(11));  // drop "spasms[0]: "
  spasms[static_cast<std::size_t>(count++)] = spasm;
}

SpasmInjection parseSpasm(const std::string& text) {
  std::vector<std::string> f;
  std::size_t from = 0;
  while (true) {
    const auto colon = text.find(':', from);
    f.push_back(text.substr(from, colon == std::string::npos ? std::string::npos : colon - from));
    if (colon == std::string::npos) break;
    from = colon + 1;
  }
  if (f.size() != 3 && f.size() != 4) throw std::invalid_argument("spasm \"" + text + "\" not understood: " + kForm);
  SpasmInjection s;
  s.start_s = number(f[0], text, "time");
  s.joint = jointIndex(f[1]).value_or(-1);
  if (s.joint < 0)
    throw std::invalid_argument("spasm \"" + text + "\": joint \"" + f[1] + "\" must be shoulder, elbow or wrist");
  s.torque_Nm = number(f[2], text, "torque");
  if (f.size() == 4) s.duration_s = number(f[3], text, "duration");
  if (!(s.start_s >= 0.0 && s.start_s <= 7200.0))
    throw std::invalid_argument("spasm \"" + text + "\": time must lie in [0, 7200] s");
  if (!(s.torque_Nm > 0.0 && s.torque_Nm <= 50.0))
    throw std::invalid_argument("spasm \"" + text + "\": torque must lie in (0, 50] N·m");
  if (!(s.duration_s > 0.0 && s.duration_s <= 120.0))
    throw std::invalid_argument("spasm \"" + text + "\": duration must lie in (0, 120] s");
  return s;
}

}  // namespace ulel::sim
