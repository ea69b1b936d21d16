#include "patients/patient_identifier.hpp"

namespace ulel::app {

std::string normalizePatientIdentifier(const QString& typed) {
  return typed.normalized(QString::NormalizationForm_C).trimmed().toStdString();
}

std::string patientIdentifierKey(std::string_view identifier) {
  const QString text = QString::fromUtf8(identifier.data(), static_cast<qsizetype>(identifier.size()));
  return text.normalized(QString::NormalizationForm_C)
      .toCaseFolded()
      .normalized(QString::NormalizationForm_C)
      .toStdString();
}

database::PatientRepository patientRepository(database::Database& db) {
  return database::PatientRepository(db, &patientIdentifierKey);
}

}  // namespace ulel::app
