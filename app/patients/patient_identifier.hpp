#pragma once
// Patient identifiers as the therapist types them: normalized before they are stored or
// looked up (Unicode NFC, white space trimmed at both ends), and compared by a key that is
// the NFC form case-folded (Unicode full case folding), so "P1", " P1" and "p1" name one
// patient. The database refuses control and invisible characters ("P1\u200b") and keeps
// the keys unique (ulel/database/patient_identifier.hpp).
#include <QString>
#include <string>
#include <string_view>

#include "ulel/database/patients.hpp"

namespace ulel::app {

/// NFC, trimmed, as UTF-8.
[[nodiscard]] std::string normalizePatientIdentifier(const QString& typed);
/// The uniqueness key: NFC of the case-folded NFC form, as UTF-8 (a database::IdentifierKeyFunction).
[[nodiscard]] std::string patientIdentifierKey(std::string_view identifier);
/// The repository with the Unicode key: use it everywhere the app touches patients.
[[nodiscard]] database::PatientRepository patientRepository(database::Database& db);

}  // namespace ulel::app
