#include "gui/shell/accounts_model.hpp"

#include <QApplication>
#include <QStyle>

namespace ulel::app {

QVariant AccountsModel::data(const QModelIndex& index, int role) const {
  const database::Therapist* t = rowAt(index.row());
  if (t == nullptr) return {};
  if (role == Qt::DecorationRole && index.column() == Status) {
    // An icon beside the word: the status never rests on colour.
    if (!t->can_login || !t->active || t->locked_until)
      return QApplication::style()->standardIcon(QStyle::SP_MessageBoxWarning);
    return QApplication::style()->standardIcon(QStyle::SP_DialogApplyButton);
  }
  if (role != Qt::DisplayRole) return {};
  switch (index.column()) {
    case User:
      return QString::fromStdString(t->username);
    case Name:
      return QString::fromStdString(t->display_name);
    case Role:
      return t->role == Role::Admin ? tr("administrator") : tr("therapist");
    case Status:
      if (!t->can_login) return tr("system account (no log-in)");
      if (!t->active) return tr("disabled");
      if (t->locked_until) return tr("locked until %1").arg(QString::fromStdString(*t->locked_until));
      return tr("active");
    case Created:
      return QString::fromStdString(t->created_at);
    default:
      return {};
  }
}

QVariant AccountsModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case User:
      return tr("User name");
    case Name:
      return tr("Name");
    case Role:
      return tr("Role");
    case Status:
      return tr("Status");
    case Created:
      return tr("Created (UTC)");
    default:
      return {};
  }
}

}  // namespace ulel::app
