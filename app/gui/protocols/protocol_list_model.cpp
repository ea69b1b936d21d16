#include "gui/protocols/protocol_list_model.hpp"

#include <QApplication>
#include <QDateTime>
#include <QLocale>
#include <QStyle>

#include "protocols/protocol_service.hpp"

namespace ulel::app {

ProtocolListModel::ProtocolListModel(std::vector<ProtocolTemplate> templates, QObject* parent)
    : RowsTableModel(ColumnCount, parent), templates_(std::move(templates)) {
  rebuild({});
}

void ProtocolListModel::reload(ProtocolService& service, const Actor& actor) {
  try {
    rebuild(service.list(actor));
  } catch (...) {
    rebuild({});
    throw;
  }
}

void ProtocolListModel::clearStored() { rebuild({}); }

void ProtocolListModel::rebuild(const std::vector<database::StoredProtocol>& stored) {
  beginResetModel();
  rows_.clear();
  for (const auto& t : templates_)
    rows_.push_back({Kind::Template, QString::fromStdString(t.prescription.id),
                     QString::fromStdString(t.prescription.name), QString()});
  for (const auto& s : stored)
    rows_.push_back({Kind::Stored, QString::fromStdString(s.id), QString::fromStdString(s.name),
                     QString::fromStdString(s.created_at)});
  endResetModel();
}

const ProtocolTemplate* ProtocolListModel::templateAt(int row) const {
  if (row < 0 || row >= static_cast<int>(templates_.size())) return nullptr;
  return &templates_[static_cast<size_t>(row)];
}

int ProtocolListModel::rowOfStored(const QString& id) const {
  for (size_t r = 0; r < rows_.size(); ++r)
    if (rows_[r].kind == Kind::Stored && rows_[r].id == id) return static_cast<int>(r);
  return -1;
}

QVariant ProtocolListModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= static_cast<int>(rows_.size())) return {};
  const Entry& e = rows_[static_cast<size_t>(index.row())];
  if (role == Qt::DisplayRole) {
    switch (index.column()) {
      case Name:
        return e.name;
      case Id:
        return e.id;
      case Source: {
        if (e.kind == Kind::Template) return tr("template");
        const QDateTime at = QDateTime::fromString(e.created_at, Qt::ISODateWithMs);
        return at.isValid() ? QLocale().toString(at.toLocalTime(), QLocale::ShortFormat) : e.created_at;
      }
      default:
        return {};
    }
  }
  if (role == Qt::DecorationRole && index.column() == Name)  // not by colour alone: an icon per kind
    return QApplication::style()->standardIcon(e.kind == Kind::Template ? QStyle::SP_FileDialogContentsView
                                                                        : QStyle::SP_DriveHDIcon);
  if (role == Qt::ToolTipRole)
    return e.kind == Kind::Template ? tr("Shipped example: use it as the start of a new protocol")
                                    : tr("Stored protocol %1").arg(e.id);
  return {};
}

QVariant ProtocolListModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Name:
      return tr("Protocol");
    case Id:
      return tr("Identifier");
    case Source:
      return tr("Stored");
    default:
      return {};
  }
}

}  // namespace ulel::app
