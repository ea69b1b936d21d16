#pragma once
// Dates and times of the database (ISO 8601, UTC) in the user's locale, for human-readable
// output only: JSON and CSV keep the stored ISO text. Under the C locale (LANG=C, or no
// locale set) the ISO text is shown unchanged, so scripts that read it see what is stored.
#include <QLocale>
#include <QString>
#include <string>

namespace ulel::app {

/// "2026-01-20" -> "20/01/2026" (fr_FR), "1/20/2026" (en_US); text that is not a date unchanged.
[[nodiscard]] QString localDate(const std::string& iso_date, const QLocale& locale = QLocale());
/// "2026-01-20T09:00:00.000Z" -> the local date and time to the minute ("20/01/2026 10:00" in Paris);
/// text that is not an ISO date-time unchanged.
[[nodiscard]] QString localDateTime(const std::string& iso_utc, const QLocale& locale = QLocale());

}  // namespace ulel::app
