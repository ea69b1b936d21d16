#pragma once
// Shared helpers of the database tests: a temporary directory, a populated
// in-memory database, and a deterministic telemetry signal.
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <string>

#include "ulel/database/database.hpp"
#include "ulel/database/patients.hpp"
#include "ulel/database/protocols_store.hpp"
#include "ulel/database/sessions.hpp"
#include "ulel/session/telemetry.hpp"

namespace ulel::database::testing {

/// A fresh directory removed (with its contents) on destruction.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("ulel_db_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline PatientData examplePatient(const std::string& identifier = "P-001") {
  PatientData p;
  p.identifier = identifier;
  p.name = "Ana Example";
  p.birth_date = "1961-04-23";
  p.sex = Sex::Female;
  p.height_m = 1.68;
  p.mass_kg = 64.5;
  p.affected_side = AffectedSide::Right;
  p.prescribed_range[1] = JointRange{0.2, 1.9};
  p.notes = "post-stroke, 6 months";
  return p;
}

inline constexpr const char* kProtocolJson = R"({"id":"elbow-v1","phases":[{"kind":"exercise","duration_s":60}]})";

/// Patient "P-001" and protocol "elbow-v1"; returns the patient id.
inline std::int64_t populate(Database& db) {
  const std::int64_t patient = PatientRepository(db).add(examplePatient());
  ProtocolStore(db).add("elbow-v1", "Elbow flexion", kProtocolJson);
  return patient;
}

inline NewSession exampleSession(std::int64_t patient_id, double stored_rate_hz = 100.0,
                                 SampleEncoding encoding = SampleEncoding::Float32) {
  NewSession s;
  s.patient_id = patient_id;
  s.protocol_id = "elbow-v1";
  s.backend = "sim";
  s.device_config_json = R"({"name":"ulel"})";
  s.controller = "computed-torque";
  s.observer = "momentum";
  s.sample_rate_hz = 1000.0;
  s.stored_rate_hz = stored_rate_hz;
  s.encoding = encoding;
  return s;
}

/// A deterministic, non-trivial sample of cycle k (1 kHz).
inline session::TelemetrySample signalSample(std::uint64_t k) {
  session::TelemetrySample s;
  s.cycle = k;
  s.t_s = static_cast<double>(k) * 1e-3;
  s.phase = k < 500 ? session::Phase::RampIn : session::Phase::Exercise;
  s.safety_flags = static_cast<std::uint32_t>((k / 700) % 3);
  for (std::size_t j = 0; j < 3; ++j) {
    const double w = 0.7 * static_cast<double>(j + 1);
    s.q_rad[j] = 0.8 * std::sin(w * s.t_s) + 0.1 * static_cast<double>(j);
    s.qd_rad[j] = 0.8 * std::sin(w * s.t_s + 0.01);
    s.dq_radps[j] = 0.8 * w * std::cos(w * s.t_s);
    s.u_Nm[j] = 3.0 * std::cos(w * s.t_s) + 1e-3 * static_cast<double>(k % 17);
    s.tau_h_hat_Nm[j] = -0.5 * std::sin(1.3 * w * s.t_s) / (1.0 + static_cast<double>(j));
  }
  return s;
}

}  // namespace ulel::database::testing
