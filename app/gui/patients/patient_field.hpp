#pragma once
// The fields of a patient record as the editor shows them, and which field an error of the
// repository is about (by its stable code and its "joint" parameter), so that the editor shows
// the repository's own message next to that field. The rules themselves stay in
// the patient repository's validation: this only places the message.
#include <optional>
#include <string>

#include "patients/patient_service.hpp"
#include "ulel/error.hpp"

namespace ulel::app {

using PatientField = database::PatientField;  ///< the fields and their names: database/patients.hpp

/// The range field of joint j (0 shoulder, 1 elbow, 2 wrist).
[[nodiscard]] PatientField rangeField(int joint) noexcept;
/// The field `error` names (codes patient.<field>.*), or nullopt for an error of the whole record.
[[nodiscard]] std::optional<PatientField> fieldOfError(const CodedError& error);
/// The field of a name changedPatientFields() returns ("elbow_range"), or nullopt.
[[nodiscard]] std::optional<PatientField> fieldOfChangeName(const std::string& name);

/// Sets field `field` of `to` to its value in `from` (the editor applies only the fields the
/// therapist changed to the record as stored now, so an edit never undoes another's edit of others).
void copyField(PatientField field, const PatientData& from, PatientData& to);

}  // namespace ulel::app
