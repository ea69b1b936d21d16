#include "ulel/protocols/protocol_file.hpp"
#include "ulel/angles.hpp"

#include "file_io.hpp"
#include "json_object_reader.hpp"

namespace ulel::protocols {
namespace {
using detail::JsonObjectReader;
using detail::Unit;
using nlohmann::json;

constexpr const char* kMissing = "protocol.file.field_missing";
constexpr Unit kAngle[] = {{"_rad", 1.0}, {"_deg", kRadPerDeg}};
constexpr Unit kSpeed[] = {{"_radps", 1.0}, {"_degps", kRadPerDeg}};
constexpr Unit kAccel[] = {{"_radps2", 1.0}, {"_degps2", kRadPerDeg}};

JointMotion readJoint(const json& obj, const std::string& path) {
  JsonObjectReader r(obj, path);
  JointMotion m;
  const auto lo = r.optionalQuantity("min", kAngle);
  const auto hi = r.optionalQuantity("max", kAngle);
  const auto centre = r.optionalQuantity("centre", kAngle);
  const auto amplitude = r.optionalQuantity("amplitude", kAngle);
  if (lo || hi) {
    if (centre || amplitude)
      r.fail("min_rad", "protocol.file.range_exclusive",
             "and centre/amplitude are exclusive: give either min/max or centre/amplitude");
    if (!lo) r.fail("min_rad", kMissing, "is missing (or min_deg)");
    if (!hi) r.fail("max_rad", kMissing, "is missing (or max_deg)");
    m.min_rad = *lo;
    m.max_rad = *hi;
  } else {
    if (!centre) r.fail("min_rad", kMissing, "is missing: give min/max or centre/amplitude (in _rad or _deg)");
    if (!amplitude) r.fail("amplitude_rad", kMissing, "is missing (or amplitude_deg)");
    m = JointMotion::fromCentreAmplitude(*centre, *amplitude);
  }
  m.period_s = r.optionalNumber("period_s");
  m.peak_speed_radps = r.optionalQuantity("peak_speed", kSpeed);
  if (m.period_s.has_value() == m.peak_speed_radps.has_value())
    r.fail("period_s", "protocol.file.one_pace", "or peak_speed_radps/peak_speed_degps: give exactly one");
  r.finish();
  return m;
}

RampLimits readRamp(const json& obj, const std::string& path) {
  JsonObjectReader r(obj, path);
  RampLimits ramp;
  if (const auto v = r.optionalNumber("min_duration_s")) ramp.min_duration_s = *v;
  if (const auto v = r.optionalQuantity("max_speed", kSpeed)) ramp.max_speed_radps = *v;
  if (const auto v = r.optionalQuantity("max_accel", kAccel)) ramp.max_accel_radps2 = *v;
  r.finish();
  return ramp;
}

Vec3 readPose(JsonObjectReader& r, const std::string& base) {
  const json* rad = r.optionalArray(base + "_rad");
  const json* dg = r.optionalArray(base + "_deg");
  if (rad && dg)
    r.fail(base + "_deg", "protocol.file.field_conflict",
           "conflicts with '" + r.field(base + "_rad") + "': give the pose once", {{"other", r.field(base + "_rad")}});
  if (!rad && !dg) r.fail(base + "_rad", kMissing, "is missing (or " + base + "_deg)");
  const json& a = rad ? *rad : *dg;
  const std::string key = base + (rad ? "_rad" : "_deg");
  if (a.size() != kJoints) r.fail(key, "protocol.file.pose_size", "must hold 3 angles (shoulder, elbow, wrist)");
  Vec3 q;
  for (int i = 0; i < kJoints; ++i) {
    if (!a[static_cast<size_t>(i)].is_number())
      r.fail(key, "protocol.file.field_type", "must hold numbers", {{"expected", "numbers"}});
    q[i] = a[static_cast<size_t>(i)].get<double>() * (rad ? 1.0 : kRadPerDeg);
  }
  return q;
}

json writeRamp(const RampLimits& r) {
  return {{"min_duration_s", r.min_duration_s},
          {"max_speed_radps", r.max_speed_radps},
          {"max_accel_radps2", r.max_accel_radps2}};
}
}  // namespace

Prescription parseProtocol(const std::string& text) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, and out_of_range for a number such as 1e999
    const std::string detail = detail::describeJsonError(e);
    throw ProtocolError("protocol.file.malformed_json", {{"detail", detail}}, "malformed JSON: " + detail);
  }
  if (!doc.is_object()) throw ProtocolError("protocol.file.not_an_object", {}, "a protocol file must be a JSON object");
  JsonObjectReader r(doc, "");
  if (r.string("format") != kProtocolFormat)
    r.fail("format", "protocol.file.format",
           std::string("must be \"") + kProtocolFormat + "\" (this is not a ULEL protocol file)",
           {{"expected", kProtocolFormat}});
  if (const int v = r.integer("version"); v != kProtocolVersion)
    r.fail(
        "version", "protocol.file.version",
        "is " + std::to_string(v) + ": unsupported (this build reads version " + std::to_string(kProtocolVersion) + ")",
        {{"version", std::int64_t{v}}, {"supported", std::int64_t{kProtocolVersion}}});

  Prescription p;
  p.id = r.string("id");
  p.name = r.string("name");
  p.notes = r.optionalString("notes").value_or("");
  const std::string mode = r.string("mode");
  if (mode == "sequential") {
    p.ordering = Ordering::Sequential;
  } else if (mode == "simultaneous") {
    p.ordering = Ordering::Simultaneous;
  } else {
    r.fail("mode", "protocol.file.mode", "must be \"sequential\" or \"simultaneous\" (got \"" + mode + "\")",
           {{"value", mode}});
  }
  if (const json* order = r.optionalArray("order")) {
    for (const json& name : *order) {
      const auto j = name.is_string() ? jointFromName(name.get<std::string>()) : std::nullopt;
      if (!j)
        r.fail("order", "protocol.file.order_joint",
               "must list joint names \"shoulder\", \"elbow\", \"wrist\" (got " + name.dump() + ")",
               {{"value", name.dump()}});
      p.order.push_back(*j);
    }
  }
  const json* joints = r.optionalObject("joints");
  if (!joints) r.fail("joints", kMissing, "is missing");
  JsonObjectReader jr(*joints, "joints.");
  for (int i = 0; i < kJoints; ++i) {
    if (const json* m = jr.optionalObject(jointName(i)))
      p.joints[static_cast<size_t>(i)] = readJoint(*m, std::string("joints.") + jointName(i) + ".");
  }
  jr.finish();
  p.repetitions = r.integer("repetitions");
  p.sets = r.optionalInteger("sets").value_or(1);
  p.rest_between_sets_s = r.optionalNumber("rest_between_sets_s").value_or(0.0);
  if (const json* pr = r.optionalObject("progressive_range")) {
    JsonObjectReader prr(*pr, "progressive_range.");
    p.progressive = ProgressiveRange{prr.number("start_fraction"), prr.integer("cycles")};
    prr.finish();
  }
  p.controller = r.string("controller");
  p.observer = r.string("observer");
  p.rest_pose_rad = readPose(r, "rest_pose");
  if (const json* ramp = r.optionalObject("ramp_in")) p.ramp_in = readRamp(*ramp, "ramp_in.");
  if (const json* ramp = r.optionalObject("ramp_out")) p.ramp_out = readRamp(*ramp, "ramp_out.");
  r.finish();
  return p;
}

std::string serializeProtocol(const Prescription& p) {
  json doc;
  doc["format"] = kProtocolFormat;
  doc["version"] = kProtocolVersion;
  doc["id"] = p.id;
  doc["name"] = p.name;
  doc["notes"] = p.notes;
  doc["mode"] = p.ordering == Ordering::Sequential ? "sequential" : "simultaneous";
  if (!p.order.empty()) {
    json order = json::array();
    for (Joint j : p.order) order.push_back(jointName(j));
    doc["order"] = order;
  }
  json joints = json::object();
  for (int i = 0; i < kJoints; ++i) {
    const auto& m = p.joints[static_cast<size_t>(i)];
    if (!m) continue;
    json jm = {{"min_rad", m->min_rad}, {"max_rad", m->max_rad}};
    if (m->period_s) jm["period_s"] = *m->period_s;
    if (m->peak_speed_radps) jm["peak_speed_radps"] = *m->peak_speed_radps;
    joints[jointName(i)] = jm;
  }
  doc["joints"] = joints;
  doc["repetitions"] = p.repetitions;
  doc["sets"] = p.sets;
  doc["rest_between_sets_s"] = p.rest_between_sets_s;
  if (p.progressive)
    doc["progressive_range"] = {{"start_fraction", p.progressive->start_fraction}, {"cycles", p.progressive->cycles}};
  doc["controller"] = p.controller;
  doc["observer"] = p.observer;
  doc["rest_pose_rad"] = {p.rest_pose_rad[0], p.rest_pose_rad[1], p.rest_pose_rad[2]};
  doc["ramp_in"] = writeRamp(p.ramp_in);
  doc["ramp_out"] = writeRamp(p.ramp_out);
  return doc.dump(2) + "\n";
}

Prescription loadProtocol(const std::string& path) {
  const std::string text = detail::readRegularFile(path, kMaxProtocolFileBytes);
  try {
    return parseProtocol(text);
  } catch (const ProtocolError& e) {
    throw withPath(e, path);
  }
}

void saveProtocol(const Prescription& p, const std::string& path) {
  detail::writeFileAtomically(path, serializeProtocol(p));
}

}  // namespace ulel::protocols
