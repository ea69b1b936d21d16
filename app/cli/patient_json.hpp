#pragma once
// JSON form of a patient record (SI units: m, kg, rad), shared by `ulel patient` and `ulel report`.
#include <QJsonObject>

#include "ulel/database/patients.hpp"

namespace ulel::app {

[[nodiscard]] QJsonObject toJson(const database::Patient& patient);

}  // namespace ulel::app
