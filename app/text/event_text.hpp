#pragma once
// The text a front end shows for a stored session event: its stable code and
// parameters turned into a translated sentence (context "ulel::event"), joint
// angles in degrees. Rows stored before events had codes, and codes without a
// sentence of their own, show the stored English message.
#include <QString>

#include "ulel/database/sessions.hpp"

namespace ulel::app {

[[nodiscard]] QString eventText(const database::StoredEvent& e);

}  // namespace ulel::app
