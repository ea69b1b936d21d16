#pragma once
// Widgets the station's pages build the same way.
#include <QString>

class QAbstractItemModel;
class QLabel;
class QTableView;
class QWidget;

namespace ulel::app {

/// A page's heading: bold, 1.3 times the font (the text is set by the page's retranslate()).
[[nodiscard]] QLabel* makePageHeading(QWidget* parent);

/// A table of records over `model`: whole rows selected (one at a time unless multi_select), the last
/// column stretched, no row numbers.
[[nodiscard]] QTableView* makeRecordTable(QWidget* parent, const QString& object_name, QAbstractItemModel* model,
                                          bool multi_select = false);

}  // namespace ulel::app
