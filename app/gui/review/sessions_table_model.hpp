#pragma once
// The review page's sessions table: one row per session of the patient's progress report
// (ReportService::progress, oldest first, the rows `ulel report` prints), columns date,
// protocol, therapist, status, duration, samples, then each trend metric per joint. Display
// text in the locale's format ("—" for a null value); Qt::UserRole holds the raw value (the
// session id in column 0, a double or an invalid QVariant for the metric columns).
#include <QAbstractTableModel>

#include "report/report_service.hpp"
#include "report/report_text.hpp"

namespace ulel::app {

class SessionsTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { Date, Protocol, Therapist, Status, Duration, Samples, FirstMetric };

  explicit SessionsTableModel(QObject* parent = nullptr) : QAbstractTableModel(parent) {}

  void setReport(const ProgressReport& report);
  [[nodiscard]] const ProgressReport& report() const noexcept { return report_; }
  /// The column of `metric` of `joint`.
  [[nodiscard]] static int metricColumn(report::TrendMetric metric, int joint) noexcept;

  [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
  [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
  [[nodiscard]] QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
  /// After a language switch: the headers and status words again.
  void retranslate();

 private:
  ProgressReport report_;
};

}  // namespace ulel::app
