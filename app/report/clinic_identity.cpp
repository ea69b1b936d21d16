#include "report/clinic_identity.hpp"

#include "ulel/database/database.hpp"

namespace ulel::app {

std::optional<database::StoredClinicIdentity> clinicIdentity(database::Database& db) {
  return database::ClinicRepository(db).get();
}

void setClinicIdentity(AccessControl& access, database::Database& db, const Actor& by,
                       const database::ClinicIdentity& identity) {
  access.require(by, Permission::ManageClinic);
  database::ClinicRepository(db).set(identity, by.therapistId());
}

}  // namespace ulel::app
