#include "cli/patient_json.hpp"

#include <QJsonValue>
#include <QString>

#include "text/joint_text.hpp"

namespace ulel::app {
namespace {
/// The key of a patient field: its name in the one table (database/patients.hpp).
QString key(database::PatientField f) { return QString::fromUtf8(database::toString(f).data()); }
}  // namespace

QJsonObject toJson(const database::Patient& p) {
  const auto& d = p.data;
  QJsonObject o;
  o["id"] = QString::fromStdString(d.identifier);
  o[key(database::PatientField::Name)] = QString::fromStdString(d.name);
  o[key(database::PatientField::BirthDate)] =
      d.birth_date ? QJsonValue(QString::fromStdString(*d.birth_date)) : QJsonValue();
  o[key(database::PatientField::Sex)] = QString::fromLatin1(database::toText(d.sex));
  o[key(database::PatientField::Height)] = d.height_m ? QJsonValue(*d.height_m) : QJsonValue();
  o[key(database::PatientField::Mass)] = d.mass_kg ? QJsonValue(*d.mass_kg) : QJsonValue();
  o[key(database::PatientField::AffectedSide)] = QString::fromLatin1(database::toText(d.affected_side));
  QJsonObject ranges;
  for (int j = 0; j < kJoints; ++j) {
    const auto& r = d.prescribed_range[static_cast<size_t>(j)];
    ranges[jointKey(j)] = r ? QJsonValue(QJsonObject{{"min_rad", r->min_rad}, {"max_rad", r->max_rad}}) : QJsonValue();
  }
  o["prescribed_range"] = ranges;
  o[key(database::PatientField::Notes)] = QString::fromStdString(d.notes);
  o[key(database::PatientField::SpasmSensitivity)] = QString::fromLatin1(session::toString(d.spasm_sensitivity));
  o["created_at"] = QString::fromStdString(p.created_at);
  o["archived"] = p.archived();
  o["archived_at"] = p.archived_at ? QJsonValue(QString::fromStdString(*p.archived_at)) : QJsonValue();
  return o;
}

QJsonObject toJson(const database::PatientOverview& v) {
  QJsonObject o = toJson(v.patient);
  o["last_session_at"] = v.last_session_at ? QJsonValue(QString::fromStdString(*v.last_session_at)) : QJsonValue();
  o["sessions_completed"] = v.sessions_completed;
  QJsonObject trend;
  for (int j = 0; j < kJoints; ++j) {
    const auto& r = v.rte[static_cast<size_t>(j)];
    trend[jointKey(j)] =
        QJsonObject{{"last_percent", r.last_percent ? QJsonValue(*r.last_percent) : QJsonValue()},
                    {"previous_percent", r.previous_percent ? QJsonValue(*r.previous_percent) : QJsonValue()},
                    {"trend", QString::fromLatin1(database::toText(r.trend()))}};
  }
  o["rte_trend"] = trend;
  return o;
}

}  // namespace ulel::app
