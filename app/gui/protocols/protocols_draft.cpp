#include "gui/protocols/protocols_page.hpp"

#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QStyle>
#include <QTableView>

#include "gui/protocols/protocol_editor.hpp"
#include "gui/protocols/protocol_list_model.hpp"
#include "gui/protocols/protocol_preview.hpp"
#include "gui/unsaved_banner.hpp"
#include "text/error_text.hpp"
#include "ulel/protocols/protocol_error.hpp"

namespace ulel::app {

namespace {

bool sameIssue(const protocols::ValidationIssue& a, const protocols::ValidationIssue& b) {
  return a.field == b.field && a.code == b.code && a.message == b.message;
}
}  // namespace

void ProtocolsPage::activated() {
  reload();
  refreshPatient();
}

void ProtocolsPage::reload() {
  const QString keep = draft_ == Draft::Stored ? draft_id_ : QString();
  if (!station().actor()) {  // logged off: nothing of the database stays on the screen
    model_->clearStored();
    draft_ = Draft::Nothing;
    draft_id_.clear();
    editor_->setEditable(false);
    editor_->setPrescription(protocols::Prescription{});
    showStatus(true, QString());
    status_icon_->clear();
    retranslate();
    return;
  }
  const bool was_new = draft_ == Draft::New;
  try {
    model_->reload(service_, *station().actor());
  } catch (const std::exception& e) {
    showStatus(false, describe(e));
  }
  refreshActions();
  if (was_new) return;  // the list was reset; the draft stays in the editor
  const int row = keep.isEmpty() ? -1 : model_->rowOfStored(keep);
  if (row >= 0) {
    selectRow(row);
  } else if (model_->rowCount() > 0 && draft_ == Draft::Nothing) {
    selectRow(0);
  }
}

void ProtocolsPage::selectRow(int row) {
  if (row < 0 || row >= model_->rowCount()) return;
  list_->setCurrentIndex(model_->index(row, 0));
  if (selectedRow() == row && draft_ != Draft::Template && draft_ != Draft::Stored) loadRow(row);
}

int ProtocolsPage::selectedRow() const {
  const QModelIndex i = list_->currentIndex();
  return i.isValid() ? i.row() : -1;
}

void ProtocolsPage::loadRow(int row) {
  if (row < 0 || row >= model_->rowCount()) {
    refreshActions();
    return;
  }
  if (hasUnsavedChanges()) {  // the list lets go of the row; it is loaded after a save or a discard
    {
      const QSignalBlocker block(list_->selectionModel());
      list_->selectionModel()->clear();
    }
    const QString id = model_->entry(row).id;
    const auto kind = model_->entry(row).kind;
    unsaved_->ask(unsavedWhat(), [this, id, kind] {
      for (int r = 0; r < model_->rowCount(); ++r)
        if (model_->entry(r).id == id && model_->entry(r).kind == kind) selectRow(r);
    });
    return;
  }
  const ProtocolListModel::Entry& e = model_->entry(row);
  if (e.kind == ProtocolListModel::Kind::Template) {
    draft_ = Draft::Template;
    draft_id_ = e.id;
    editor_->setEditable(false);
    editor_->setPrescription(model_->templateAt(row)->prescription);
  } else {
    if (!station().actor()) return;
    try {
      const protocols::Prescription p = service_.get(*station().actor(), e.id.toStdString());
      draft_ = Draft::Stored;
      draft_id_ = e.id;
      editor_->setEditable(false);
      editor_->setPrescription(p);
    } catch (const std::exception& ex) {
      showStatus(false, describe(ex));
    }
  }
  retranslate();
}

QString ProtocolsPage::uniqueId(const QString& base) const {
  QString id = base + QStringLiteral("-copy");
  for (int n = 2; model_->storedIdExists(id); ++n) id = base + QStringLiteral("-copy-%1").arg(n);
  return id;
}

void ProtocolsPage::startNew(const protocols::Prescription& from, bool duplicate) {
  protocols::Prescription p = from;
  const QString base = QString::fromStdString(from.id);
  p.id = (model_->storedIdExists(base) || duplicate ? uniqueId(base) : base).toStdString();
  if (duplicate) p.name = tr("%1 (copy)").arg(QString::fromStdString(from.name)).toStdString();
  draft_ = Draft::New;
  draft_id_.clear();
  list_->clearSelection();
  editor_->setEditable(true);
  editor_->setPrescription(p);
  draft_start_ = editor_->prescription();
  showStatus(true, tr("Started from %1.").arg(base));
  retranslate();
}

void ProtocolsPage::revalidate() {
  const protocols::Prescription p = editor_->prescription();
  std::vector<protocols::ValidationIssue> refusals = service_.check(p);
  std::vector<protocols::ValidationIssue> warnings;
  if (patient_row_) {
    for (auto& i : service_.check(p, patient_range_)) {
      bool known = false;
      for (const auto& r : refusals) known = known || sameIssue(i, r);
      if (!known) warnings.push_back(std::move(i));
    }
  }
  if (draft_ == Draft::New) {  // what the store would refuse besides the validation
    if (model_->storedIdExists(QString::fromStdString(p.id)))
      refusals.push_back({"id",
                          tr("a protocol with id '%1' already exists").arg(QString::fromStdString(p.id)).toStdString(),
                          std::string(),
                          {}});
    if (p.name.empty()) refusals.push_back({"name", tr("the name must not be empty").toStdString(), std::string(), {}});
  }
  editor_->showIssues(refusals, warnings);
  preview_->showPrescription(p, service_.device());
}

bool ProtocolsPage::save() {
  if (draft_ != Draft::New || !station().actor()) return false;
  const protocols::Prescription p = editor_->prescription();
  try {
    service_.add(*station().actor(), p, database::ProtocolOrigin::Created);
  } catch (const std::exception& e) {
    showStatus(false, tr("Not saved: %1").arg(describe(e)));
    return false;
  }
  draft_ = Draft::Nothing;
  reload();
  selectRow(model_->rowOfStored(QString::fromStdString(p.id)));
  showStatus(true, tr("Saved protocol %1.").arg(QString::fromStdString(p.id)));
  return true;
}

bool ProtocolsPage::hasUnsavedChanges() const {
  return draft_ == Draft::New && editor_->prescription() != draft_start_;
}

QString ProtocolsPage::unsavedWhat() const {
  return tr("the new protocol %1").arg(QString::fromStdString(editor_->prescription().id));
}

void ProtocolsPage::discardDraft() {
  if (draft_ != Draft::New) return;
  draft_ = Draft::Nothing;
  draft_id_.clear();
  editor_->setEditable(false);
  editor_->setPrescription(protocols::Prescription{});
  showStatus(true, tr("The new protocol was discarded."));
  retranslate();
}

void ProtocolsPage::discardAtLogOff(LogOffReason reason) {
  unsaved_->dismiss();
  if (!hasUnsavedChanges() || !station().actor()) return;
  const std::string subject = "protocol:" + editor_->prescription().id;
  station().recordDraftDiscard(reason, subject, "the new protocol, not saved");
  discardDraft();
}

void ProtocolsPage::refreshActions() {
  const bool logged_in = station().actor().has_value();
  const bool session = station().activeSession() != nullptr;
  const int row = selectedRow();
  use_template_->setEnabled(logged_in && draft_ == Draft::Template && model_->templateAt(row) != nullptr);
  duplicate_->setEnabled(logged_in && draft_ == Draft::Stored);
  import_->setEnabled(logged_in && !session);
  export_->setEnabled(logged_in && !session && draft_ == Draft::Stored);
  import_->setToolTip(session ? tr("Not while a session runs") : QString());
  export_->setToolTip(session ? tr("Not while a session runs") : QString());
  save_->setEnabled(logged_in && draft_ == Draft::New);
  assign_->setEnabled(logged_in && draft_ == Draft::Stored && patient_row_.has_value());
  unassign_->setEnabled(logged_in && patient_row_.has_value() && assigned_->currentItem() != nullptr);
}

void ProtocolsPage::showStatus(bool ok, const QString& text) {
  status_ok_ = ok;
  status_text_ = text;
  status_->setText(text);
  status_->setStyleSheet(ok ? QString() : QStringLiteral("color: #b00020;"));
  const int px = style()->pixelMetric(QStyle::PM_SmallIconSize);
  status_icon_->setPixmap(
      style()->standardIcon(ok ? QStyle::SP_MessageBoxInformation : QStyle::SP_MessageBoxCritical).pixmap(px, px));
}

QString ProtocolsPage::describe(const std::exception& e) const {
  if (const auto* coded = dynamic_cast<const CodedError*>(&e)) return errorText(*coded);
  return QString::fromUtf8(e.what());
}

}  // namespace ulel::app
