#pragma once
// Search and sort over PatientTableModel: a row matches when its identifier or its name
// contains the search text, without regard to case (Unicode case folding, as identifiers are
// compared); sorting uses PatientTableModel::kSortRole, so dates, counts and trends sort by
// what they mean rather than by their display text.
#include <QSortFilterProxyModel>
#include <QString>

namespace ulel::app {

class PatientFilterProxy : public QSortFilterProxyModel {
  Q_OBJECT
 public:
  explicit PatientFilterProxy(QObject* parent = nullptr);

  /// The search text (trimmed); empty shows every row.
  void setSearchText(const QString& text);
  [[nodiscard]] QString searchText() const { return search_; }

 protected:
  [[nodiscard]] bool filterAcceptsRow(int source_row, const QModelIndex& source_parent) const override;
  [[nodiscard]] bool lessThan(const QModelIndex& left, const QModelIndex& right) const override;

 private:
  QString search_;  // case-folded
};

}  // namespace ulel::app
