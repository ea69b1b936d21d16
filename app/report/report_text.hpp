#pragma once
// The words and number formats of the progress review, shared by the GUI's review page, the
// PDF report and the CSV exports: the six trend metrics (name, unit, precision, value of a
// joint's results), the session status in the reader's language, and locale-aware numbers
// and dates (QLocale). Translation context "ReportText".
#include <QDateTime>
#include <QLocale>
#include <QString>
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "ulel/database/sessions.hpp"

namespace ulel::app::report {

/// The per-joint numbers a patient's progress is followed by, session after session.
enum class TrendMetric : std::uint8_t { Rte, Mcv, TauHRms, TauHPeak, Stiffness, Viscosity };
inline constexpr std::array kTrendMetrics{TrendMetric::Rte,      TrendMetric::Mcv,       TrendMetric::TauHRms,
                                          TrendMetric::TauHPeak, TrendMetric::Stiffness, TrendMetric::Viscosity};

/// Stable key ("rte", "mcv", "tau-h-rms", "tau-h-peak", "stiffness", "viscosity"): object names, file names.
[[nodiscard]] QString metricKey(TrendMetric m);
/// The metric's name in the reader's language, e.g. "Relative tracking error (RTE)".
[[nodiscard]] QString metricTitle(TrendMetric m);
/// Short column heading, e.g. "RTE", "τh RMS".
[[nodiscard]] QString metricShortName(TrendMetric m);
/// SI unit as shown: "%", "N·m", "N·m/rad", "N·m·s/rad".
[[nodiscard]] QString metricUnit(TrendMetric m);
/// Decimals shown (the CLI's text report uses the same).
[[nodiscard]] int metricPrecision(TrendMetric m) noexcept;
/// The metric of one joint's stored results; nullopt where it was not computed or was withheld.
[[nodiscard]] std::optional<double> metricValue(const database::JointResult& r, TrendMetric m) noexcept;

/// "completed", "stopped", ... in the reader's language.
[[nodiscard]] QString statusText(session::SessionStatus s);
/// A stored ISO-8601 UTC time ("2026-12-15T07:00:00Z", with or without milliseconds) as a UTC
/// QDateTime; invalid if the text is not such a time.
[[nodiscard]] QDateTime parseStoredTime(const std::string& iso_utc);
/// The time in the local time zone, in the locale's short date and time format.
[[nodiscard]] QString formatDateTime(const QDateTime& t, const QLocale& locale = QLocale());
/// The number in the locale's format with `precision` decimals; "—" for nullopt (never a zero).
[[nodiscard]] QString formatNumber(const std::optional<double>& v, int precision, const QLocale& locale = QLocale());
/// A duration in seconds as "m:ss" (or "h:mm:ss"); "—" for nullopt.
[[nodiscard]] QString formatDuration(const std::optional<double>& seconds);

}  // namespace ulel::app::report
