#pragma once
// The patient list as a table: one row per PatientOverview (one query for all, see
// ulel/database/patient_overview.hpp). Columns: identifier, name, last session (the date in the
// locale's short format), sessions completed, and one column per joint with two trends over the
// last two completed sessions: the RTE's, then the MCV's (the maximal control value max|u|).
// Each trend is one line: an arrow icon (the way the value went) and the metric with a word
// ("RTE better"); lower is better for both. Colour only repeats what icon and word say.
// kTrendLinesRole gives a trend cell's lines (TrendCellDelegate paints them, one icon each);
// Qt::DisplayRole joins them with a line break, with no arrow character (the icon is the arrow).
// kSortRole gives each cell a value that sorts as the column means (ISO date, count, trend
// order: the RTE's, then the MCV's), so a proxy sorts by any column.
#include <QColor>
#include <QIcon>
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "gui/rows_table_model.hpp"
#include "patients/patient_service.hpp"

namespace ulel::app {

class PatientTableModel : public RowsTableModel<PatientOverview> {
  Q_OBJECT
 public:
  enum Column : int {
    Identifier,
    Name,
    LastSession,
    SessionsDone,
    ShoulderTrend,  ///< the joint's RTE and MCV trends
    ElbowTrend,
    WristTrend,
    ColumnCount
  };
  /// The trends of a joint's cell, in line order.
  enum class TrendMetric { Rte, Mcv };
  static constexpr std::array<TrendMetric, 2> kTrendMetrics{TrendMetric::Rte, TrendMetric::Mcv};
  /// The value a column sorts by (QString, qlonglong or int).
  static constexpr int kSortRole = Qt::UserRole + 1;
  /// The patient's database id (qlonglong), on every cell.
  static constexpr int kPatientIdRole = Qt::UserRole + 2;
  /// True for an archived patient (bool).
  static constexpr int kArchivedRole = Qt::UserRole + 3;
  /// A trend cell's lines (QVariantList of TrendLine, one per kTrendMetrics entry).
  static constexpr int kTrendLinesRole = Qt::UserRole + 4;

  explicit PatientTableModel(QObject* parent = nullptr);

  void setPatients(std::vector<PatientOverview> patients) { setRows(std::move(patients)); }
  [[nodiscard]] const std::vector<PatientOverview>& patients() const noexcept { return rows(); }
  /// The row of patient `id`, or nullopt.
  [[nodiscard]] std::optional<int> rowOf(std::int64_t id) const;
  /// The joint (0 shoulder, 1 elbow, 2 wrist) of a trend column, or -1 for another column.
  [[nodiscard]] static int jointOfColumn(int column) noexcept;
  /// The trend of `metric` of `joint` in row `row`.
  [[nodiscard]] RteTrend trend(int row, int joint, TrendMetric metric) const;

  [[nodiscard]] QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation,
                                    int role = Qt::DisplayRole) const override;

 private:
  std::array<QIcon, 4> icons_;  ///< trendIcon() of each RteTrend, in enum order
};

/// One line of a trend cell: what TrendCellDelegate paints.
struct TrendLine {
  QIcon icon;     ///< trendIcon()
  QString text;   ///< "RTE better": the metric and trendText(), no arrow character
  QColor colour;  ///< repeats the word (invalid: the view's text colour)
};

/// "better", "worse", "steady", "n/a" (no trend) in the user's language (for RTE and MCV lower is better).
[[nodiscard]] QString trendText(RteTrend trend);
/// The way the value went as an arrow icon (down, up, right; a dash if unknown), drawn for
/// high-DPI screens; the same for every metric.
[[nodiscard]] QIcon trendIcon(RteTrend trend);

}  // namespace ulel::app

Q_DECLARE_METATYPE(ulel::app::TrendLine)
