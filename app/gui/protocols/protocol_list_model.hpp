#pragma once
// The protocols screen's list: the templates (shipped examples, embedded) first, then every stored
// protocol (database::ProtocolStore, read through ProtocolService with the actor's permission).
// Columns: name, identifier, source (template, or the date it was stored).
#include <optional>
#include <vector>

#include "gui/protocols/protocol_templates.hpp"
#include "gui/rows_table_model.hpp"
#include "protocols/protocol_service.hpp"

namespace ulel::app {

class Actor;
class ProtocolService;

enum class ProtocolListKind { Template, Stored };
/// One row of the list.
struct ProtocolListEntry {
  ProtocolListKind kind = ProtocolListKind::Template;
  QString id;
  QString name;
  QString created_at;  ///< stored protocols only (ISO-8601 UTC)
};

class ProtocolListModel : public RowsTableModel<ProtocolListEntry> {
  Q_OBJECT
 public:
  enum Column { Name = 0, Id, Source, ColumnCount };
  using Kind = ProtocolListKind;
  using Entry = ProtocolListEntry;

  explicit ProtocolListModel(std::vector<ProtocolTemplate> templates, QObject* parent = nullptr);

  /// Re-reads the stored protocols (ViewProtocols; throws AccessError, DatabaseError: the list
  /// then holds the templates only).
  void reload(ProtocolService& service, const Actor& actor);
  void clearStored();

  [[nodiscard]] const Entry& entry(int row) const { return rows_.at(static_cast<size_t>(row)); }
  /// The template of a template row, nullptr otherwise.
  [[nodiscard]] const ProtocolTemplate* templateAt(int row) const;
  /// The row of the stored protocol `id`, or -1.
  [[nodiscard]] int rowOfStored(const QString& id) const;
  [[nodiscard]] bool storedIdExists(const QString& id) const { return rowOfStored(id) >= 0; }

  [[nodiscard]] QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation,
                                    int role = Qt::DisplayRole) const override;

 private:
  void rebuild(const std::vector<database::StoredProtocol>& stored);

  std::vector<ProtocolTemplate> templates_;
};

}  // namespace ulel::app
