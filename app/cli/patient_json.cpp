#include "cli/patient_json.hpp"

#include <QJsonValue>
#include <QString>

#include "text/joint_text.hpp"

namespace ulel::app {
QJsonObject toJson(const database::Patient& p) {
  const auto& d = p.data;
  QJsonObject o;
  o["id"] = QString::fromStdString(d.identifier);
  o["name"] = QString::fromStdString(d.name);
  o["birth_date"] = d.birth_date ? QJsonValue(QString::fromStdString(*d.birth_date)) : QJsonValue();
  o["sex"] = QString::fromLatin1(database::toText(d.sex));
  o["height_m"] = d.height_m ? QJsonValue(*d.height_m) : QJsonValue();
  o["mass_kg"] = d.mass_kg ? QJsonValue(*d.mass_kg) : QJsonValue();
  o["affected_side"] = QString::fromLatin1(database::toText(d.affected_side));
  QJsonObject ranges;
  for (int j = 0; j < kJoints; ++j) {
    const auto& r = d.prescribed_range[static_cast<size_t>(j)];
    ranges[jointKey(j)] = r ? QJsonValue(QJsonObject{{"min_rad", r->min_rad}, {"max_rad", r->max_rad}}) : QJsonValue();
  }
  o["prescribed_range"] = ranges;
  o["notes"] = QString::fromStdString(d.notes);
  o["spasm_sensitivity"] = QString::fromLatin1(session::toString(d.spasm_sensitivity));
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
