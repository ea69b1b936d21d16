#include "ulel/database/progress_report.hpp"

#include "ulel/database/database.hpp"
#include "ulel/database/therapists.hpp"

namespace ulel::database {

MetricTrend computeTrend(const std::vector<std::pair<double, double>>& points) {
  MetricTrend t;
  t.count = static_cast<int>(points.size());
  if (points.empty()) return t;
  t.first = points.front().second;
  t.last = points.back().second;
  t.change = *t.last - *t.first;
  if (points.size() < 2) return t;
  const double n = static_cast<double>(points.size());
  double mx = 0.0, my = 0.0;
  for (const auto& [x, y] : points) {
    mx += x;
    my += y;
  }
  mx /= n;
  my /= n;
  double sxy = 0.0, sxx = 0.0;
  for (const auto& [x, y] : points) {
    sxy += (x - mx) * (y - my);
    sxx += (x - mx) * (x - mx);
  }
  if (sxx > 0.0) t.slope_per_session = sxy / sxx;
  return t;
}

ProgressReport buildProgressReport(Database& db, std::int64_t patient_id) {
  ProgressReport report;
  report.patient = PatientRepository(db).get(patient_id);
  const TherapistRepository therapists(db);
  for (const SessionRecord& s : SessionRepository(db).listByPatient(patient_id)) {
    std::optional<std::string> who;
    if (s.therapist_id) who = therapists.get(*s.therapist_id).username;
    report.sessions.push_back({s.id, s.started_at, s.protocol_id, s.protocol_name, s.duration_s, s.status, s.joints,
                               s.samples_stored, who, s.note});
  }
  for (std::size_t j = 0; j < kJoints; ++j) {
    std::vector<std::pair<double, double>> rte, k, b;
    for (std::size_t i = 0; i < report.sessions.size(); ++i) {
      const JointResult& r = report.sessions[i].joints[j];
      const double x = static_cast<double>(i);
      if (r.rte_percent) rte.emplace_back(x, *r.rte_percent);
      if (r.stiffness_Nm_per_rad) k.emplace_back(x, *r.stiffness_Nm_per_rad);
      if (r.viscosity_Nms_per_rad) b.emplace_back(x, *r.viscosity_Nms_per_rad);
    }
    report.trend[j] = {computeTrend(rte), computeTrend(k), computeTrend(b)};
  }
  return report;
}

}  // namespace ulel::database
