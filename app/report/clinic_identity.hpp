#pragma once
// The clinic's identity for every front end (the GUI's settings, `ulel clinic`): read by anyone,
// set by an admin (Permission::ManageClinic; a refusal is audited by AccessControl), validated
// and audited by database::ClinicRepository. The reports' header shows it (report_data.hpp).
#include <optional>

#include "access/access_control.hpp"
#include "ulel/database/clinic.hpp"

namespace ulel::database {
class Database;
}

namespace ulel::app {

/// nullopt until an admin has set it.
[[nodiscard]] std::optional<database::StoredClinicIdentity> clinicIdentity(database::Database& db);
/// Throws AccessDenied (not an admin), database::ValidationError (clinic.name.invalid,
/// clinic.contact.invalid); nothing changes then.
/// `access` checks the actor (the front end's AccessControl on the same database).
void setClinicIdentity(AccessControl& access, database::Database& db, const Actor& by,
                       const database::ClinicIdentity& identity);

}  // namespace ulel::app
