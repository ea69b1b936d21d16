#pragma once
// What the GUI's table models share: a flat vector of rows, one row per element, a fixed number
// of columns, a reset on every new set of rows, and a retranslate() that makes views repaint the
// headers and cells after a language switch. A model derives from RowsTableModel<Row> and writes
// only data() and headerData() (and what else it needs).
#include <QAbstractTableModel>
#include <cstddef>
#include <utility>
#include <vector>

namespace ulel::app {

template <typename Row>
class RowsTableModel : public QAbstractTableModel {
 public:
  explicit RowsTableModel(int columns, QObject* parent = nullptr) : QAbstractTableModel(parent), columns_(columns) {}

  /// Replaces the rows (a reset: views keep no stale row).
  void setRows(std::vector<Row> rows) {
    beginResetModel();
    rows_ = std::move(rows);
    endResetModel();
  }
  [[nodiscard]] const std::vector<Row>& rows() const noexcept { return rows_; }
  /// The row `row`, or nullptr if there is none.
  [[nodiscard]] const Row* rowAt(int row) const {
    return row >= 0 && row < static_cast<int>(rows_.size()) ? &rows_[static_cast<std::size_t>(row)] : nullptr;
  }

  [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override {
    return parent.isValid() ? 0 : static_cast<int>(rows_.size());
  }
  [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override {
    return parent.isValid() ? 0 : columns_;
  }

  /// The headers and cells are translated: views repaint after a language switch.
  void retranslate() {
    Q_EMIT headerDataChanged(Qt::Horizontal, 0, columns_ - 1);
    if (!rows_.empty()) Q_EMIT dataChanged(index(0, 0), index(rowCount() - 1, columns_ - 1));
  }

 protected:
  std::vector<Row> rows_;

 private:
  int columns_;
};

}  // namespace ulel::app
