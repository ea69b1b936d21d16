#pragma once
// The joints' names at the front end, from the one table (ulel/joints.hpp): the stable
// name for JSON keys, option names and machine-read tables, and the name in the user's
// language for messages; and the joints' angles as the front end shows them, in degrees.
#include <QLocale>
#include <QString>

namespace ulel::app {

/// "shoulder", "elbow", "wrist" (stable, never translated); "unknown joint" out of range.
[[nodiscard]] QString jointKey(int joint);
/// The joint's name in the user's language ("épaule" under a French locale).
[[nodiscard]] QString jointLabel(int joint);
/// An angle (rad) in degrees (angles.hpp), in the locale's number format, without the ° sign.
[[nodiscard]] QString degreesText(double rad, int decimals = 1, const QLocale& locale = QLocale());

}  // namespace ulel::app
