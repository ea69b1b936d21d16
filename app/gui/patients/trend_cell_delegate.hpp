#pragma once
// Paints a trend cell of the patient list: one line per PatientTableModel::TrendLine (kTrendLinesRole),
// each its own arrow icon and its text ("RTE better") in the line's colour, over the usual
// selection and alternating background. Other cells as QStyledItemDelegate paints them. Holds no
// rule: what a line says is the model's.
#include <QStyledItemDelegate>

namespace ulel::app {

class TrendCellDelegate : public QStyledItemDelegate {
  Q_OBJECT
 public:
  using QStyledItemDelegate::QStyledItemDelegate;

  void paint(QPainter* painter, const QStyleOptionViewItem& option, const QModelIndex& index) const override;
  [[nodiscard]] QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override;

  static constexpr int kIconSide = 16;  ///< px, as the icons are drawn
  static constexpr int kMargin = 4;     ///< px left and right of the lines
  static constexpr int kGap = 4;        ///< px between an icon and its text
};

}  // namespace ulel::app
