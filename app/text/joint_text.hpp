#pragma once
// The joints' names at the front end, from the one table (ulel/joints.hpp): the stable
// name for JSON keys, option names and machine-read tables, and the name in the user's
// language for messages.
#include <QString>

namespace ulel::app {

/// "shoulder", "elbow", "wrist" (stable, never translated); "unknown joint" out of range.
[[nodiscard]] QString jointKey(int joint);
/// The joint's name in the user's language ("épaule" under a French locale).
[[nodiscard]] QString jointLabel(int joint);

}  // namespace ulel::app
