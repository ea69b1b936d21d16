#include "ulel/hardware/can_device_config_file.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "config_file_loading.hpp"
#include "ulel/hardware/canopen/drive_profile.hpp"

namespace ulel::hardware {

namespace {
using json = nlohmann::json;

/// A CAN-section rule broken: one stable code, the English sentence (naming the field) as its problem.
[[nodiscard]] DeviceConfigError canInvalid(const std::string& english) {
  return DeviceConfigError("device_config.invalid", {{"problem", english}}, english);
}

void rejectUnknown(const json& o, const std::set<std::string>& known, const std::string& where) {
  for (const auto& [key, value] : o.items()) {
    if (!known.count(key))
      throw DeviceConfigError("device_config.unknown_field", {{"field", where + key}},
                              "unknown field '" + where + key + "'");
  }
}
const json* object(const json& parent, const char* key, const std::string& where) {
  if (!parent.contains(key)) return nullptr;
  const json& v = parent.at(key);
  if (!v.is_object()) throw canInvalid("field '" + where + key + "' must be an object");
  return &v;
}
// An integer field within [lo, hi], if present.
template <class T>
void readInt(const json& o, const char* key, const std::string& where, long long lo, long long hi, T& out) {
  if (!o.contains(key)) return;
  const json& v = o.at(key);
  if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi) {
    throw canInvalid("field '" + where + key + "' must be an integer within " + std::to_string(lo) + ".." +
                     std::to_string(hi));
  }
  out = static_cast<T>(v.get<long long>());
}
}  // namespace

CanDeviceConfig parseCanDeviceConfig(const std::string& json_text) {
  CanDeviceConfig c;
  c.robot.device = parseDeviceConfig(json_text);  // validates the device part, and the JSON itself
  const json doc = json::parse(json_text);
  c.document = doc.dump();  // nlohmann's objects keep their keys sorted: canonical
  const json* can = object(doc, "can", "");
  if (can == nullptr) return c;
  const std::string w = "can.";
  rejectUnknown(*can,
                {"interface", "bitrate_bps", "period_ms", "master_node", "heartbeat_ms", "timeouts_ms",
                 "max_missed_cycles", "joints"},
                w);
  if (can->contains("interface")) {
    const json& v = can->at("interface");
    if (!v.is_string() || v.get<std::string>().empty() || v.get<std::string>().size() > 15)
      throw canInvalid("field 'can.interface' must be an interface name of 1 to 15 characters (can0)");
    c.interface = v.get<std::string>();
  }
  long long bitrate = static_cast<long long>(c.robot.bitrate_bps);
  readInt(*can, "bitrate_bps", w, 10'000, 1'000'000, bitrate);
  c.robot.bitrate_bps = static_cast<double>(bitrate);
  if (can->contains("period_ms")) {
    int ms = 0;
    readInt(*can, "period_ms", w, 1, 10, ms);
    if (!isSupportedCanPeriodMs(ms)) throw canInvalid("field 'can.period_ms' must be 1, 2, 5 or 10");
    c.robot.period_s = 1e-3 * ms;
  }
  readInt(*can, "master_node", w, 1, 127, c.robot.master_node);
  readInt(*can, "max_missed_cycles", w, 0, 100, c.robot.max_missed_cycles);
  if (const json* hb = object(*can, "heartbeat_ms", w)) {
    rejectUnknown(*hb, {"master", "drives"}, w + "heartbeat_ms.");
    readInt(*hb, "master", w + "heartbeat_ms.", 1, 10'000, c.robot.master_heartbeat_ms);
    readInt(*hb, "drives", w + "heartbeat_ms.", 1, 10'000, c.robot.drive_heartbeat_ms);
  }
  if (const json* t = object(*can, "timeouts_ms", w)) {
    const std::string wt = w + "timeouts_ms.";
    rejectUnknown(*t, {"drive_consumer", "master_consumer", "sdo", "lifecycle"}, wt);
    readInt(*t, "drive_consumer", wt, 1, 65'535, c.robot.drive_consumer_ms);
    readInt(*t, "master_consumer", wt, 1, 65'535, c.robot.master_consumer_ms);
    long long sdo_ms = c.robot.sdo_timeout_ns / 1'000'000, life_ms = c.robot.lifecycle_timeout_ns / 1'000'000;
    readInt(*t, "sdo", wt, 1, 60'000, sdo_ms);
    readInt(*t, "lifecycle", wt, 1, 600'000, life_ms);
    c.robot.sdo_timeout_ns = sdo_ms * 1'000'000;
    c.robot.lifecycle_timeout_ns = life_ms * 1'000'000;
  }
  if (can->contains("joints")) {
    const json& joints = can->at("joints");
    if (!joints.is_array() || joints.size() != kJoints)
      throw canInvalid("field 'can.joints' must be an array of exactly 3 objects (shoulder, elbow, wrist)");
    for (int j = 0; j < kJoints; ++j) {
      const std::string wj = w + "joints[" + std::to_string(j) + "].";
      const json& o = joints.at(static_cast<std::size_t>(j));
      if (!o.is_object()) throw canInvalid("field '" + wj.substr(0, wj.size() - 1) + "' must be an object");
      rejectUnknown(o, {"node", "profile", "direction", "offset_rad", "counts_per_rev", "reference_rad"}, wj);
      readInt(o, "node", wj, 1, 127, c.robot.nodes[static_cast<std::size_t>(j)]);
      if (o.contains("profile")) {
        const json& p = o.at("profile");
        const auto profile = p.is_string() ? canopen::parseDriveProfile(p.get<std::string>()) : std::nullopt;
        if (!profile) throw canInvalid("field '" + wj + "profile' must be \"epos4\" or \"epos2\"");
        c.robot.profiles[static_cast<std::size_t>(j)] = *profile;
      }
      if (o.contains("direction")) {
        const json& d = o.at("direction");
        if (!d.is_number_integer() || (d.get<int>() != 1 && d.get<int>() != -1))
          throw canInvalid("field '" + wj + "direction' must be 1 or -1");
        c.robot.directions[static_cast<std::size_t>(j)] = d.get<int>();
      }
      if (o.contains("offset_rad")) {
        const json& v = o.at("offset_rad");
        if (!v.is_number() || !std::isfinite(v.get<double>()) || std::abs(v.get<double>()) > 10.0)
          throw canInvalid("field '" + wj + "offset_rad' must be a number within -10..10 rad");
        c.robot.offsets_rad[j] = v.get<double>();
      }
      if (o.contains("reference_rad")) {  // the reference pose's angle: within the joint's range
        const json& v = o.at("reference_rad");
        const auto& spec = c.robot.device.joints[static_cast<std::size_t>(j)];
        if (!v.is_number() || !(v.get<double>() >= spec.q_min_rad && v.get<double>() <= spec.q_max_rad))
          throw canInvalid("field '" + wj + "reference_rad' must be a number within the joint's range " +
                           std::to_string(spec.q_min_rad) + ".." + std::to_string(spec.q_max_rad) + " rad");
        c.robot.reference_pose_rad[j] = v.get<double>();
      }
      if (o.contains("counts_per_rev")) {  // one value for the three encoders (CanopenRobotConfig)
        long long counts = 0;
        readInt(o, "counts_per_rev", wj, 4, 1 << 24, counts);
        if (j > 0 && static_cast<double>(counts) != c.robot.counts_per_rev)
          throw canInvalid("field '" + wj + "counts_per_rev' must equal joints[0]'s (one encoder type)");
        c.robot.counts_per_rev = static_cast<double>(counts);
      }
    }
    for (int j = 0; j < kJoints; ++j) {
      for (int k = 0; k < j; ++k) {
        if (c.robot.nodes[static_cast<std::size_t>(j)] == c.robot.nodes[static_cast<std::size_t>(k)])
          throw canInvalid("field 'can.joints[" + std::to_string(j) + "].node' repeats joints[" + std::to_string(k) +
                           "]'s node id");
      }
    }
  }
  if (c.robot.drive_consumer_ms <= c.robot.master_heartbeat_ms)
    throw canInvalid("field 'can.timeouts_ms.drive_consumer' must exceed can.heartbeat_ms.master");
  if (c.robot.master_consumer_ms <= c.robot.drive_heartbeat_ms)
    throw canInvalid("field 'can.timeouts_ms.master_consumer' must exceed can.heartbeat_ms.drives");
  return c;
}

CanDeviceConfig loadCanDeviceConfig(const std::string& path) {
  return detail::loadConfigFile(path, [](const std::string& text) { return parseCanDeviceConfig(text); });
}

}  // namespace ulel::hardware
