#pragma once
// The audit trail as a table: the rows `ulel audit list` prints (oldest first): id, time (UTC),
// actor, action, subject, details.

#include "audit/audit_service.hpp"
#include "gui/rows_table_model.hpp"

namespace ulel::app {

class AuditModel : public RowsTableModel<AuditEntry> {
  Q_OBJECT
 public:
  enum Column { Id, At, Actor, Action, Subject, Details, kColumns };
  explicit AuditModel(QObject* parent = nullptr) : RowsTableModel(kColumns, parent) {}

  [[nodiscard]] QVariant data(const QModelIndex& index, int role) const override;
  [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
};

}  // namespace ulel::app
