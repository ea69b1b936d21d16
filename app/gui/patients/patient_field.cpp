#include "gui/patients/patient_field.hpp"

#include <string_view>
#include <variant>

#include "ulel/joints.hpp"

namespace ulel::app {
namespace {

bool startsWith(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

}  // namespace

PatientField rangeField(int joint) noexcept { return database::rangeField(static_cast<std::size_t>(joint)); }

std::optional<PatientField> fieldOfError(const CodedError& error) {
  const std::string& code = error.code();
  if (startsWith(code, "patient.identifier.")) return PatientField::Identifier;
  if (startsWith(code, "patient.name.")) return PatientField::Name;
  if (startsWith(code, "patient.birth_date.")) return PatientField::BirthDate;
  if (startsWith(code, "patient.height.")) return PatientField::Height;
  if (startsWith(code, "patient.mass.")) return PatientField::Mass;
  if (startsWith(code, "patient.range.")) {
    if (const ErrorValue* joint = findParam(error.params(), "joint")) {
      if (const auto* name = std::get_if<std::string>(joint)) {
        if (const auto j = jointIndex(*name)) return rangeField(*j);
      }
    }
  }
  return std::nullopt;
}

std::optional<PatientField> fieldOfChangeName(const std::string& name) { return database::parsePatientField(name); }

void copyField(PatientField field, const PatientData& from, PatientData& to) {
  switch (field) {
    case PatientField::Identifier:
      to.identifier = from.identifier;
      return;
    case PatientField::Name:
      to.name = from.name;
      return;
    case PatientField::BirthDate:
      to.birth_date = from.birth_date;
      return;
    case PatientField::Sex:
      to.sex = from.sex;
      return;
    case PatientField::Height:
      to.height_m = from.height_m;
      return;
    case PatientField::Mass:
      to.mass_kg = from.mass_kg;
      return;
    case PatientField::AffectedSide:
      to.affected_side = from.affected_side;
      return;
    case PatientField::ShoulderRange:
      to.prescribed_range[0] = from.prescribed_range[0];
      return;
    case PatientField::ElbowRange:
      to.prescribed_range[1] = from.prescribed_range[1];
      return;
    case PatientField::WristRange:
      to.prescribed_range[2] = from.prescribed_range[2];
      return;
    case PatientField::Notes:
      to.notes = from.notes;
      return;
    case PatientField::SpasmSensitivity:
      to.spasm_sensitivity = from.spasm_sensitivity;
      return;
  }
}

}  // namespace ulel::app
