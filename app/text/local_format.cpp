#include "text/local_format.hpp"

#include <QDate>
#include <QDateTime>
#include <QTimeZone>

namespace ulel::app {
namespace {

/// The locale's short date with a four-digit year: a clinical record never abbreviates the year.
QString dateFormat(const QLocale& locale) {
  QString f = locale.dateFormat(QLocale::ShortFormat);
  if (!f.contains(QLatin1String("yyyy"))) f.replace(QLatin1String("yy"), QLatin1String("yyyy"));
  return f;
}

bool isC(const QLocale& locale) { return locale.language() == QLocale::C; }

}  // namespace

QString localDate(const std::string& iso_date, const QLocale& locale) {
  const QString text = QString::fromStdString(iso_date);
  if (isC(locale)) return text;
  const QDate date = QDate::fromString(text, Qt::ISODate);
  return date.isValid() ? locale.toString(date, dateFormat(locale)) : text;
}

QString localDateTime(const std::string& iso_utc, const QLocale& locale) {
  const QString text = QString::fromStdString(iso_utc);
  if (isC(locale)) return text;
  QDateTime at = QDateTime::fromString(text, Qt::ISODateWithMs);
  if (!at.isValid()) at = QDateTime::fromString(text, Qt::ISODate);
  if (!at.isValid()) return text;
  if (at.timeSpec() == Qt::LocalTime) at.setTimeZone(QTimeZone::utc());  // the database stores UTC
  const QDateTime local = at.toLocalTime();
  return locale.toString(local, dateFormat(locale) + QLatin1Char(' ') + locale.timeFormat(QLocale::ShortFormat));
}

}  // namespace ulel::app
