#include "gui/patients/compact_header_view.hpp"

#include <QStyle>
#include <algorithm>

namespace ulel::app {

QSize CompactHeaderView::sectionSizeFromContents(int logical_index) const {
  QSize size = QHeaderView::sectionSizeFromContents(logical_index);
  if (!isSortIndicatorShown()) return size;
  const int mark = style()->pixelMetric(QStyle::PM_HeaderMarkSize, nullptr, this);
  // QHeaderView added size.height() + margin for the indicator: keep the mark's size instead.
  size.rwidth() += std::min(0, mark - size.height());
  return size;
}

}  // namespace ulel::app
