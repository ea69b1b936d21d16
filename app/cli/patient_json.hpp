#pragma once
// JSON form of a patient record (SI units: m, kg, rad), shared by `ulel patient` and `ulel report`,
// and of the patient list's overview.
#include <QJsonObject>

#include "patients/patient_service.hpp"

namespace ulel::app {

/// The record, with "archived" (bool) and "archived_at" (ISO-8601 UTC or null).
[[nodiscard]] QJsonObject toJson(const database::Patient& patient);
/// The record as above, plus "last_session_at" (or null), "sessions_completed", and "rte_trend":
/// per joint {"last_percent", "previous_percent" (or null), "trend": down|steady|up|unknown}.
[[nodiscard]] QJsonObject toJson(const database::PatientOverview& overview);

}  // namespace ulel::app
