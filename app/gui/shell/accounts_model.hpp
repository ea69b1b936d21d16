#pragma once
// The accounts as a table (AccessControl::listAccounts: admins only): user name, name, role,
// status (active, disabled, locked until, system account) and when it was created.

#include "accounts/account_service.hpp"
#include "gui/rows_table_model.hpp"

namespace ulel::app {

class AccountsModel : public RowsTableModel<database::Therapist> {
  Q_OBJECT
 public:
  enum Column { User, Name, Role, Status, Created, kColumns };
  explicit AccountsModel(QObject* parent = nullptr) : RowsTableModel(kColumns, parent) {}

  [[nodiscard]] QVariant data(const QModelIndex& index, int role) const override;
  [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
};

}  // namespace ulel::app
