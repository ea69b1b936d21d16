#pragma once
// A horizontal header whose sections are as wide as their text plus room for the sort arrow.
// QHeaderView reserves the header's whole height beside every label for the sort indicator
// (about 34 px for a two-line label), which pushed the patient list's columns past a 1280 px
// window; this reserves the indicator's own size (QStyle::PM_HeaderMarkSize) and a margin.
#include <QHeaderView>

namespace ulel::app {

class CompactHeaderView : public QHeaderView {
  Q_OBJECT
 public:
  /// Clickable sections (sorting by a click), as QTableView's own header.
  explicit CompactHeaderView(QWidget* parent = nullptr) : QHeaderView(Qt::Horizontal, parent) {
    setSectionsClickable(true);
  }

 protected:
  [[nodiscard]] QSize sectionSizeFromContents(int logical_index) const override;
};

}  // namespace ulel::app
