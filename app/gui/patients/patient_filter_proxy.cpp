#include "gui/patients/patient_filter_proxy.hpp"

#include "gui/patients/patient_table_model.hpp"

namespace ulel::app {

PatientFilterProxy::PatientFilterProxy(QObject* parent) : QSortFilterProxyModel(parent) {
  setSortRole(PatientTableModel::kSortRole);
  setSortCaseSensitivity(Qt::CaseInsensitive);
  setSortLocaleAware(true);
}

void PatientFilterProxy::setSearchText(const QString& text) {
  const QString folded = text.trimmed().normalized(QString::NormalizationForm_C).toCaseFolded();
  if (folded == search_) return;
  search_ = folded;
  invalidateFilter();
}

bool PatientFilterProxy::filterAcceptsRow(int source_row, const QModelIndex& source_parent) const {
  if (search_.isEmpty()) return true;
  for (const int column : {PatientTableModel::Identifier, PatientTableModel::Name}) {
    const QString text =
        sourceModel()->index(source_row, column, source_parent).data(PatientTableModel::kSortRole).toString();
    if (text.normalized(QString::NormalizationForm_C).toCaseFolded().contains(search_)) return true;
  }
  return false;
}

bool PatientFilterProxy::lessThan(const QModelIndex& left, const QModelIndex& right) const {
  const QVariant l = left.data(PatientTableModel::kSortRole);
  const QVariant r = right.data(PatientTableModel::kSortRole);
  if (l.typeId() == QMetaType::QString && r.typeId() == QMetaType::QString) {
    const int c = QString::localeAwareCompare(l.toString().toCaseFolded(), r.toString().toCaseFolded());
    if (c != 0) return c < 0;
  } else if (l != r) {
    return QVariant::compare(l, r) == QPartialOrdering::Less;
  }
  // Ties: by identifier, so the order is stable and the same on every run.
  const QString li =
      sourceModel()->index(left.row(), PatientTableModel::Identifier).data(PatientTableModel::kSortRole).toString();
  const QString ri =
      sourceModel()->index(right.row(), PatientTableModel::Identifier).data(PatientTableModel::kSortRole).toString();
  return li.toCaseFolded() < ri.toCaseFolded();
}

}  // namespace ulel::app
