#pragma once
// `ulel patient edit|archive|restore`: changing a stored patient (PatientRepository::modify,
// archive, restore). Each needs Permission::ManagePatients and names the patient with --patient.
#include <QStringList>

namespace ulel::app {

int runPatientEdit(const QStringList& args);
int runPatientArchive(const QStringList& args);
int runPatientRestore(const QStringList& args);

}  // namespace ulel::app
