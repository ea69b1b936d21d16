#pragma once
// The options of a patient record's fields, one definition shared by `ulel patient add` and
// `ulel patient edit`: --id, --name, --height, --mass, --birth-date, --sex, --side,
// --range-shoulder|elbow|wrist (degrees, MIN,MAX), --notes, --spasm-sensitivity.
// add shows each field's default in its help; edit has none (an option not given keeps the
// stored value), and there --id gives the patient a new identifier.
#include <QCommandLineParser>

#include "patients/patient_service.hpp"

namespace ulel::app {

enum class PatientOptionsFor { Add, Edit };

void addPatientFieldOptions(QCommandLineParser& parser, PatientOptionsFor use);

/// True if at least one field option is given.
[[nodiscard]] bool anyPatientFieldOption(const QCommandLineParser& parser);

/// Sets in `data` each field whose option is given (degrees become rad); the others keep their
/// value. Throws UsageError naming the option for a malformed value; the database validates the
/// rest (ranges, dates, identifier rules) with its own messages.
void applyPatientFieldOptions(const QCommandLineParser& parser, database::PatientData& data);

}  // namespace ulel::app
