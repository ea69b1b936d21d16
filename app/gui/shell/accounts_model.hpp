#pragma once
// The accounts as a table (AccessControl::listAccounts: admins only): user name, name, role,
// status (active, disabled, locked until, system account) and when it was created.
#include <QAbstractTableModel>
#include <vector>

#include "accounts/account_service.hpp"

namespace ulel::app {

class AccountsModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { User, Name, Role, Status, Created, kColumns };
  using QAbstractTableModel::QAbstractTableModel;

  void setAccounts(std::vector<database::Therapist> accounts);
  [[nodiscard]] const database::Therapist* account(int row) const;

  [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
  [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
  [[nodiscard]] QVariant data(const QModelIndex& index, int role) const override;
  [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
  /// Translated headers and statuses after a language switch.
  void retranslate();

 private:
  std::vector<database::Therapist> accounts_;
};

}  // namespace ulel::app
