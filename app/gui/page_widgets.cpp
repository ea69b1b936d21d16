#include "gui/page_widgets.hpp"

#include <QHeaderView>
#include <QLabel>
#include <QTableView>

namespace ulel::app {

QLabel* makePageHeading(QWidget* parent) {
  auto* heading = new QLabel(parent);
  QFont f = heading->font();
  f.setBold(true);
  f.setPointSizeF(f.pointSizeF() * 1.3);
  heading->setFont(f);
  return heading;
}

QTableView* makeRecordTable(QWidget* parent, const QString& object_name, QAbstractItemModel* model, bool multi_select) {
  auto* table = new QTableView(parent);
  table->setObjectName(object_name);
  table->setModel(model);
  table->setSelectionBehavior(QAbstractItemView::SelectRows);
  if (!multi_select) table->setSelectionMode(QAbstractItemView::SingleSelection);
  table->horizontalHeader()->setStretchLastSection(true);
  table->verticalHeader()->setVisible(false);
  return table;
}

}  // namespace ulel::app
