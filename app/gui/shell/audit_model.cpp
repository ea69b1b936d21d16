#include "gui/shell/audit_model.hpp"

namespace ulel::app {

QVariant AuditModel::data(const QModelIndex& index, int role) const {
  const AuditEntry* row = rowAt(index.row());
  if (row == nullptr) return {};
  const AuditEntry& e = *row;
  if (role == Qt::TextAlignmentRole && index.column() == Id)
    return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
  if (role != Qt::DisplayRole && role != Qt::ToolTipRole) return {};
  switch (index.column()) {
    case Id:
      return QVariant::fromValue(static_cast<qlonglong>(e.id));
    case At:
      return QString::fromStdString(e.at);
    case Actor:
      return e.actor ? QString::fromStdString(*e.actor) : QStringLiteral("-");  // as `ulel audit list`
    case Action:
      return QString::fromStdString(e.action);
    case Subject:
      return QString::fromStdString(e.subject);
    case Details:
      return QString::fromStdString(e.details);
    default:
      return {};
  }
}

QVariant AuditModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Id:
      return tr("No.");
    case At:
      return tr("Time (UTC)");
    case Actor:
      return tr("Account");
    case Action:
      return tr("Action");
    case Subject:
      return tr("Subject");
    case Details:
      return tr("Details");
    default:
      return {};
  }
}

}  // namespace ulel::app
