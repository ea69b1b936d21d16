#include "ulel/hardware/device_config_file.hpp"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "config_file_loading.hpp"
#include "ulel/observe/observer_kind.hpp"

namespace ulel::hardware {
namespace {
using nlohmann::json;
constexpr const char* kFormat = "ulel-device-config";
constexpr int kVersion = 1;

[[noreturn]] void typeError(const std::string& field, const char* expected, const std::string& what) {
  throw DeviceConfigError("device_config.field_type", {{"field", field}, {"expected", std::string(expected)}},
                          "field '" + field + "' " + what);
}

void rejectUnknown(const json& obj, const std::set<std::string>& known, const std::string& where) {
  for (const auto& [key, _] : obj.items()) {
    if (!known.count(key))
      throw DeviceConfigError("device_config.unknown_field", {{"field", where + key}},
                              "unknown field '" + where + key + "'");
  }
}

void readNumber(const json& obj, const char* key, const std::string& where, double& out) {
  if (!obj.contains(key)) return;
  const json& v = obj.at(key);
  if (!v.is_number()) typeError(where + key, "number", "must be a number");
  out = v.get<double>();
}

struct JointField {
  const char* name;
  double model::JointSpec::*member;
};
constexpr JointField kJointFields[] = {
    {"q_min_rad", &model::JointSpec::q_min_rad},
    {"q_max_rad", &model::JointSpec::q_max_rad},
    {"transmission_ratio", &model::JointSpec::transmission_ratio},
    {"nominal_speed_radps", &model::JointSpec::nominal_speed_radps},
    {"nominal_torque_Nm", &model::JointSpec::nominal_torque_Nm},
    {"peak_torque_Nm", &model::JointSpec::peak_torque_Nm},
    {"motor_inertia_kgm2", &model::JointSpec::motor_inertia_kgm2},
    {"torque_constant_NmpA", &model::JointSpec::torque_constant_NmpA},
};

struct GeometryField {
  const char* name;
  double model::Geometry::*member;
};
constexpr GeometryField kGeometryFields[] = {
    {"l1_m", &model::Geometry::l1_m}, {"l2_m", &model::Geometry::l2_m},
    {"r3_m", &model::Geometry::r3_m}, {"l3_m", &model::Geometry::l3_m},
    {"l4_m", &model::Geometry::l4_m}, {"gravity_mps2", &model::Geometry::gravity_mps2},
};
}  // namespace

model::DeviceConfig parseDeviceConfig(const std::string& text) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number such as 1e999
    std::string what = e.what();
    if (const auto end = what.find("] "); what.rfind("[json.exception.", 0) == 0 && end != std::string::npos)
      what.erase(0, end + 2);
    throw DeviceConfigError("device_config.malformed_json", {{"detail", what}}, "malformed JSON: " + what);
  }
  if (!doc.is_object())
    throw DeviceConfigError("device_config.not_an_object", {}, "the device configuration must be a JSON object");
  rejectUnknown(doc,
                {"format", "version", "geometry", "chi", "joints", "nominal_model_includes_reflected_inertia",
                 "max_session_s", "default_observer", "can"},  // "can": can_device_config_file.hpp
                "");
  if (!doc.contains("format") || doc.at("format") != kFormat)
    throw DeviceConfigError("device_config.format", {{"expected", std::string(kFormat)}},
                            std::string("field 'format' must be \"") + kFormat + "\"");
  if (!doc.contains("version") || !doc.at("version").is_number_integer())
    typeError("version", "integer", "must be an integer");
  if (doc.at("version").get<int>() != kVersion)
    throw DeviceConfigError("device_config.version",
                            {{"version", doc.at("version").dump()}, {"supported", std::int64_t{kVersion}}},
                            "unsupported device configuration version " + doc.at("version").dump() +
                                " (this build reads version " + std::to_string(kVersion) + ")");

  model::DeviceConfig c = model::defaultDeviceConfig();
  if (doc.contains("geometry")) {
    const json& g = doc.at("geometry");
    if (!g.is_object()) typeError("geometry", "object", "must be an object");
    std::set<std::string> known;
    for (const auto& f : kGeometryFields) {
      known.insert(f.name);
      readNumber(g, f.name, "geometry.", c.geometry.*(f.member));
    }
    rejectUnknown(g, known, "geometry.");
  }
  if (doc.contains("chi")) {
    const json& chi = doc.at("chi");
    if (!chi.is_object()) typeError("chi", "object", "must be an object of the 19 named base parameters");
    std::set<std::string> known;
    for (int i = 0; i < kParams; ++i) {
      const char* name = model::chiNames()[static_cast<size_t>(i)];
      known.insert(name);
      readNumber(chi, name, "chi.", c.chi[i]);
    }
    rejectUnknown(chi, known, "chi.");
  }
  if (doc.contains("joints")) {
    const json& joints = doc.at("joints");
    if (!joints.is_array() || joints.size() != kJoints)
      typeError("joints", "three_objects", "must be an array of exactly 3 objects (shoulder, elbow, wrist)");
    for (size_t j = 0; j < kJoints; ++j) {
      const std::string where = "joints[" + std::to_string(j) + "].";
      if (!joints[j].is_object()) typeError(where.substr(0, where.size() - 1), "object", "must be an object");
      std::set<std::string> known;
      for (const auto& f : kJointFields) {
        known.insert(f.name);
        readNumber(joints[j], f.name, where, c.joints[j].*(f.member));
      }
      rejectUnknown(joints[j], known, where);
    }
  }
  if (doc.contains("nominal_model_includes_reflected_inertia")) {
    const json& b = doc.at("nominal_model_includes_reflected_inertia");
    if (!b.is_boolean()) typeError("nominal_model_includes_reflected_inertia", "boolean", "must be true or false");
    c.nominal_model_includes_reflected_inertia = b.get<bool>();
  }
  readNumber(doc, "max_session_s", "", c.max_session_s);
  if (doc.contains("default_observer")) {
    const json& o = doc.at("default_observer");
    if (!o.is_string())
      typeError("default_observer", "observer",
                "must be a string naming an observer (" + observe::observerNameList(false) + ")");
    c.default_observer = o.get<std::string>();
  }
  if (auto problem = model::validate(c))
    throw DeviceConfigError("device_config.invalid", {{"problem", *problem}},
                            "invalid device configuration: " + *problem);
  return c;
}

model::DeviceConfig loadDeviceConfig(const std::string& path) {
  return detail::loadConfigFile(path, [](const std::string& text) { return parseDeviceConfig(text); });
}

std::string serializeDeviceConfig(const model::DeviceConfig& c) {
  json doc;
  doc["format"] = kFormat;
  doc["version"] = kVersion;
  for (const auto& f : kGeometryFields) doc["geometry"][f.name] = c.geometry.*(f.member);
  for (int i = 0; i < kParams; ++i) doc["chi"][model::chiNames()[static_cast<size_t>(i)]] = c.chi[i];
  doc["joints"] = json::array();
  for (const auto& spec : c.joints) {
    json j;
    for (const auto& f : kJointFields) j[f.name] = spec.*(f.member);
    doc["joints"].push_back(j);
  }
  doc["nominal_model_includes_reflected_inertia"] = c.nominal_model_includes_reflected_inertia;
  doc["max_session_s"] = c.max_session_s;
  doc["default_observer"] = c.default_observer;
  return doc.dump(2) + "\n";
}

void saveDeviceConfig(const model::DeviceConfig& c, const std::string& path) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out)
      throw DeviceConfigError("device_config.cannot_write", {{"path", tmp}},
                              "cannot write device configuration '" + tmp + "'");
    out << serializeDeviceConfig(c);
    out.flush();
    if (!out)
      throw DeviceConfigError("device_config.cannot_write", {{"path", tmp}},
                              "failed writing device configuration '" + tmp + "'");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw DeviceConfigError("device_config.cannot_write", {{"path", path}},
                            "cannot move '" + tmp + "' to '" + path + "'");
}

}  // namespace ulel::hardware
