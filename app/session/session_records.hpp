#pragma once
// The stored records of a session that front ends show (its row, its events, a patient), re-exported
// from the database layer so that front ends include no database header.
#include "ulel/database/error.hpp"
#include "ulel/database/patients.hpp"
#include "ulel/database/sessions.hpp"

namespace ulel::app {

using database::DatabaseError;
using database::NotFoundError;
using database::Patient;
using database::SessionRecord;
using database::StoredEvent;

}  // namespace ulel::app
