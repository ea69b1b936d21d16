#pragma once
// Display names of the stable tokens the database and the name tables hold (session status and
// phase, patient sex, affected side, spasm sensitivity, account role, controller and observer
// names, audit problem kinds), in the reader's language (translation context "ulel::enum").
// The tokens themselves stay in storage and in machine-readable output (CSV, JSON); a front end
// calls these only where it writes prose or a label for a person.
#include <QString>
#include <string_view>

#include "ulel/database/audit.hpp"
#include "ulel/database/patients.hpp"
#include "ulel/database/therapists.hpp"
#include "ulel/session/phase.hpp"
#include "ulel/session/spasm_detector.hpp"
#include "ulel/session/telemetry.hpp"

namespace ulel::app {

/// "completed", "stopped", "faulted", … (lower case, for a sentence).
[[nodiscard]] QString sessionStatusText(session::SessionStatus s);
/// "ramp-in", "exercise", "paused", … (lower case).
[[nodiscard]] QString phaseText(session::Phase p);
/// "female", "male", "other", "not specified".
[[nodiscard]] QString sexText(database::Sex s);
/// "left", "right", "both", "none".
[[nodiscard]] QString affectedSideText(database::AffectedSide s);
/// "low", "medium", "high".
[[nodiscard]] QString spasmSensitivityText(session::SpasmSensitivity s);
/// "therapist", "administrator".
[[nodiscard]] QString roleText(database::Role r);
/// "edited", "inserted", "missing", "tail" (what the audit check found), translated.
[[nodiscard]] QString auditProblemText(database::AuditProblemKind k);

/// A controller's display name for a table name ("aitsmc" → "AITSMC"); an unknown name as it is.
[[nodiscard]] QString controllerTitle(std::string_view name);
/// What the controller does, in the reader's language; empty for an unknown name.
[[nodiscard]] QString controllerDescription(std::string_view name);
/// An observer's display name ("sm-momentum" → "SM momentum", "none" → "no observer").
[[nodiscard]] QString observerTitle(std::string_view name);
/// What the observer does, in the reader's language; empty for an unknown name.
[[nodiscard]] QString observerDescription(std::string_view name);

}  // namespace ulel::app
