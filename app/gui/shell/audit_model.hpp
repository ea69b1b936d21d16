#pragma once
// The audit trail as a table: the rows `ulel audit list` prints (oldest first): id, time (UTC),
// actor, action, subject, details.
#include <QAbstractTableModel>
#include <vector>

#include "audit/audit_service.hpp"

namespace ulel::app {

class AuditModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { Id, At, Actor, Action, Subject, Details, kColumns };
  using QAbstractTableModel::QAbstractTableModel;

  void setEntries(std::vector<AuditEntry> entries);
  [[nodiscard]] const std::vector<AuditEntry>& entries() const noexcept { return entries_; }

  [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
  [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
  [[nodiscard]] QVariant data(const QModelIndex& index, int role) const override;
  [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
  void retranslate();

 private:
  std::vector<AuditEntry> entries_;
};

}  // namespace ulel::app
