#include "gui/protocols/protocols_page.hpp"

#include <QFileDialog>

#include "gui/protocols/protocol_editor.hpp"
#include "gui/protocols/protocol_list_model.hpp"

namespace ulel::app {

void ProtocolsPage::openImportDialog() {
  if (station().activeSession() != nullptr || dialog_) return;
  auto* d = new QFileDialog(this, tr("Import a protocol (JSON)"));
  d->setObjectName(QStringLiteral("importDialog"));
  d->setAttribute(Qt::WA_DeleteOnClose);
  d->setOption(QFileDialog::DontUseNativeDialog);
  d->setAcceptMode(QFileDialog::AcceptOpen);
  d->setFileMode(QFileDialog::ExistingFile);
  d->setNameFilters({tr("Protocol files (*.json)"), tr("All files (*)")});
  connect(d, &QFileDialog::fileSelected, this, [this](const QString& path) { importFile(path); });
  dialog_ = d;
  d->open();  // not exec(): no nested event loop
}

void ProtocolsPage::openExportDialog() {
  if (station().activeSession() != nullptr || dialog_ || draft_ != Draft::Stored) return;
  auto* d = new QFileDialog(this, tr("Export the protocol (JSON)"));
  d->setObjectName(QStringLiteral("exportDialog"));
  d->setAttribute(Qt::WA_DeleteOnClose);
  d->setOption(QFileDialog::DontUseNativeDialog);
  d->setAcceptMode(QFileDialog::AcceptSave);
  d->setDefaultSuffix(QStringLiteral("json"));
  d->setNameFilters({tr("Protocol files (*.json)")});
  d->selectFile(draft_id_ + QStringLiteral(".json"));
  const QString id = draft_id_;
  connect(d, &QFileDialog::fileSelected, this, [this, id](const QString& path) {
    if (draft_ == Draft::Stored && draft_id_ == id) exportFile(path);
  });
  dialog_ = d;
  d->open();
}

void ProtocolsPage::importFile(const QString& path) {
  if (!station().actor()) return;
  try {
    const protocols::Prescription p = service_.importFile(*station().actor(), path.toStdString());
    draft_ = Draft::Nothing;
    reload();
    selectRow(model_->rowOfStored(QString::fromStdString(p.id)));
    showStatus(true, tr("Imported protocol %1 from %2.").arg(QString::fromStdString(p.id), path));
  } catch (const std::exception& e) {
    showStatus(false, tr("Not imported: %1").arg(describe(e)));
  }
}

void ProtocolsPage::exportFile(const QString& path) {
  if (!station().actor()) return;
  try {
    service_.exportFile(*station().actor(), draft_id_.toStdString(), path.toStdString());
    showStatus(true, tr("Exported protocol %1 to %2.").arg(draft_id_, path));
  } catch (const std::exception& e) {
    showStatus(false, tr("Not exported: %1").arg(describe(e)));
  }
}

}  // namespace ulel::app
