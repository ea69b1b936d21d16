#include "gui/patients/trend_cell_delegate.hpp"

#include <QApplication>
#include <QPainter>
#include <algorithm>

#include "gui/patients/patient_table_model.hpp"

namespace ulel::app {
namespace {

QList<TrendLine> linesOf(const QModelIndex& index) {
  QList<TrendLine> out;
  for (const QVariant& v : index.data(PatientTableModel::kTrendLinesRole).toList())
    if (v.canConvert<TrendLine>()) out.push_back(v.value<TrendLine>());
  return out;
}

}  // namespace

void TrendCellDelegate::paint(QPainter* painter, const QStyleOptionViewItem& option, const QModelIndex& index) const {
  const QList<TrendLine> lines = linesOf(index);
  if (lines.isEmpty()) {
    QStyledItemDelegate::paint(painter, option, index);
    return;
  }
  QStyleOptionViewItem opt = option;
  initStyleOption(&opt, index);
  opt.text.clear();  // the lines are painted below, each with its icon
  opt.icon = QIcon();
  opt.features &= ~QStyleOptionViewItem::HasDecoration;
  const QWidget* widget = option.widget;
  QStyle* style = widget ? widget->style() : QApplication::style();
  style->drawControl(QStyle::CE_ItemViewItem, &opt, painter, widget);

  const bool selected = (option.state & QStyle::State_Selected) != 0;
  const QFontMetrics fm(option.font);
  const int line_h = std::max(fm.height(), kIconSide);
  const int total_h = line_h * static_cast<int>(lines.size());
  int y = option.rect.top() + std::max(0, (option.rect.height() - total_h) / 2);
  painter->save();
  painter->setFont(option.font);
  for (const TrendLine& line : lines) {
    const QRect icon_rect(option.rect.left() + kMargin, y + (line_h - kIconSide) / 2, kIconSide, kIconSide);
    line.icon.paint(painter, icon_rect, Qt::AlignCenter, selected ? QIcon::Selected : QIcon::Normal);
    const QRect text_rect(icon_rect.right() + 1 + kGap, y, option.rect.right() - icon_rect.right() - kGap - kMargin,
                          line_h);
    const QPalette::ColorRole role = selected ? QPalette::HighlightedText : QPalette::Text;
    painter->setPen(!selected && line.colour.isValid() ? line.colour : option.palette.color(role));
    painter->drawText(text_rect, Qt::AlignLeft | Qt::AlignVCenter,
                      fm.elidedText(line.text, Qt::ElideRight, text_rect.width()));
    y += line_h;
  }
  painter->restore();
}

QSize TrendCellDelegate::sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const {
  const QList<TrendLine> lines = linesOf(index);
  if (lines.isEmpty()) return QStyledItemDelegate::sizeHint(option, index);
  QStyleOptionViewItem opt = option;
  initStyleOption(&opt, index);
  const QFontMetrics fm(opt.font);
  int text_w = 0;
  for (const TrendLine& line : lines) text_w = std::max(text_w, fm.horizontalAdvance(line.text));
  const int line_h = std::max(fm.height(), kIconSide);
  return {kMargin + kIconSide + kGap + text_w + 2 + kMargin, line_h * static_cast<int>(lines.size()) + 4};
}

}  // namespace ulel::app
