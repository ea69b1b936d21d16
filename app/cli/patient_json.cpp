#include "cli/patient_json.hpp"
#include "text/joint_text.hpp"

#include <QJsonValue>
#include <QString>

namespace ulel::app {
namespace {}  // namespace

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
  return o;
}

}  // namespace ulel::app
