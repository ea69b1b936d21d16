#include "gui/protocols/protocols_page.hpp"

#include <QApplication>
#include <QFileDialog>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QStyle>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>
#include <array>

#include "gui/protocols/protocol_editor.hpp"
#include "gui/protocols/protocol_list_model.hpp"
#include "gui/protocols/protocol_preview.hpp"
#include "gui/protocols/si_spin_box.hpp"
#include "gui/station.hpp"
#include "gui/unsaved_banner.hpp"
#include "text/error_text.hpp"
#include "text/joint_text.hpp"
#include "ulel/angles.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/error.hpp"
#include "ulel/protocols/protocol_error.hpp"

namespace ulel::app {
namespace {

QPushButton* button(const QString& name, QStyle::StandardPixmap icon, QWidget* parent) {
  auto* b = new QPushButton(parent);
  b->setObjectName(name);
  b->setIcon(QApplication::style()->standardIcon(icon));
  b->setMinimumHeight(36);
  return b;
}

bool sameIssue(const protocols::ValidationIssue& a, const protocols::ValidationIssue& b) {
  return a.field == b.field && a.code == b.code && a.message == b.message;
}

}  // namespace

ProtocolsPage::ProtocolsPage(Station& station, QWidget* parent)
    : StationPage(station, parent), service_(station.database(), station.access()) {
  setObjectName(QStringLiteral("protocols"));
  model_ = new ProtocolListModel(protocolTemplates(), this);

  // Left: the list, its actions, the patient's assignments.
  auto* left = new QWidget(this);
  auto* lv = new QVBoxLayout(left);
  list_ = new QTableView(left);
  list_->setObjectName(QStringLiteral("protocolList"));
  list_->setModel(model_);
  list_->setSelectionBehavior(QAbstractItemView::SelectRows);
  list_->setSelectionMode(QAbstractItemView::SingleSelection);
  list_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  list_->verticalHeader()->hide();
  list_->horizontalHeader()->setSectionResizeMode(ProtocolListModel::Name, QHeaderView::Stretch);
  list_->horizontalHeader()->setSectionResizeMode(ProtocolListModel::Id, QHeaderView::Interactive);
  list_->horizontalHeader()->resizeSection(ProtocolListModel::Id, 150);
  list_->horizontalHeader()->setSectionResizeMode(ProtocolListModel::Source, QHeaderView::ResizeToContents);
  list_->setWordWrap(false);
  lv->addWidget(list_, 1);
  actions_ = new QGridLayout();
  use_template_ = button(QStringLiteral("useTemplateButton"), QStyle::SP_FileIcon, left);
  duplicate_ = button(QStringLiteral("duplicateButton"), QStyle::SP_FileDialogNewFolder, left);
  import_ = button(QStringLiteral("importButton"), QStyle::SP_DialogOpenButton, left);
  export_ = button(QStringLiteral("exportButton"), QStyle::SP_DialogSaveButton, left);
  lv->addLayout(actions_);
  placeActions(2);
  patient_box_ = new QGroupBox(left);
  auto* pv = new QVBoxLayout(patient_box_);
  patient_ = new QLabel(patient_box_);
  patient_->setObjectName(QStringLiteral("patientLabel"));
  patient_->setWordWrap(true);
  pv->addWidget(patient_);
  assigned_ = new QListWidget(patient_box_);
  assigned_->setObjectName(QStringLiteral("assignedList"));
  assigned_->setMaximumHeight(110);
  pv->addWidget(assigned_);
  auto* ab = new QVBoxLayout();  // one under the other: the column stays narrow, the texts whole
  assign_ = button(QStringLiteral("assignButton"), QStyle::SP_ArrowRight, patient_box_);
  unassign_ = button(QStringLiteral("unassignButton"), QStyle::SP_DialogDiscardButton, patient_box_);
  ab->addWidget(assign_);
  ab->addWidget(unassign_);
  pv->addLayout(ab);
  lv->addWidget(patient_box_);

  // Middle: what is shown, save, the status, the editor.
  auto* middle = new QWidget(this);
  auto* mv = new QVBoxLayout(middle);
  unsaved_ = new UnsavedBanner([this] { return save(); }, [this] { discardDraft(); }, middle);
  mv->addWidget(unsaved_);
  auto* head = new QHBoxLayout();
  draft_label_ = new QLabel(middle);
  draft_label_->setObjectName(QStringLiteral("draftLabel"));
  draft_label_->setWordWrap(true);
  head->addWidget(draft_label_, 1);
  save_ = button(QStringLiteral("protocolSaveButton"), QStyle::SP_DialogApplyButton, middle);
  head->addWidget(save_);
  mv->addLayout(head);
  auto* status = new QHBoxLayout();
  status_icon_ = new QLabel(middle);
  status_icon_->setObjectName(QStringLiteral("protocolStatusIcon"));
  status_ = new QLabel(middle);
  status_->setObjectName(QStringLiteral("protocolStatus"));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  status->addWidget(status_icon_, 0, Qt::AlignTop);
  status->addWidget(status_, 1);
  mv->addLayout(status);
  editor_ = new ProtocolEditor();
  editor_->setObjectName(QStringLiteral("protocolEditor"));
  auto* scroll = new QScrollArea(middle);
  scroll->setObjectName(QStringLiteral("protocolEditorScroll"));
  scroll->setWidget(editor_);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll_ = scroll;
  mv->addWidget(scroll, 1);

  // Right: the preview.
  preview_ = new ProtocolPreview(this);
  preview_->setObjectName(QStringLiteral("protocolPreview"));

  // The three columns share the width (fitColumns()); the therapist may move the handles, and
  // then the page keeps what they chose. Each column has a minimum that keeps its texts whole.
  split_ = new QSplitter(Qt::Horizontal, this);
  split_->setObjectName(QStringLiteral("protocolsSplitter"));
  split_->addWidget(left);
  split_->addWidget(middle);
  split_->addWidget(preview_);
  split_->setStretchFactor(0, 2);
  split_->setStretchFactor(1, 3);
  split_->setStretchFactor(2, 5);
  split_->setChildrenCollapsible(false);
  connect(split_, &QSplitter::splitterMoved, this, [this] { user_sized_ = true; });
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(split_);

  connect(list_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) { loadRow(current.isValid() ? current.row() : -1); });
  connect(editor_, &ProtocolEditor::changed, this, [this] { revalidate(); });
  connect(use_template_, &QPushButton::clicked, this, [this] {
    if (const ProtocolTemplate* t = model_->templateAt(selectedRow())) startNew(t->prescription, false);
  });
  connect(duplicate_, &QPushButton::clicked, this, [this] { startNew(editor_->prescription(), true); });
  connect(save_, &QPushButton::clicked, this, [this] { (void)save(); });
  connect(import_, &QPushButton::clicked, this, [this] {
    if (hasUnsavedChanges()) {
      unsaved_->ask(unsavedWhat(), [this] { openImportDialog(); });
      return;
    }
    openImportDialog();
  });
  connect(export_, &QPushButton::clicked, this, [this] { openExportDialog(); });
  connect(assign_, &QPushButton::clicked, this, [this] { assign(); });
  connect(unassign_, &QPushButton::clicked, this, [this] { unassign(); });
  connect(assigned_, &QListWidget::currentRowChanged, this, [this] { refreshActions(); });
  connect(&station, &Station::currentPatientChanged, this, [this] { refreshPatient(); });
  connect(&station, &Station::loggingOff, this, [this](LogOffReason reason) { discardAtLogOff(reason); });
  connect(&station, &Station::actorChanged, this, [this] {
    unsaved_->dismiss();
    reload();
  });
  connect(&station, &Station::activeSessionChanged, this, [this](bool running) {
    if (QFileDialog* d = dialog_.data(); running && d != nullptr) d->reject();  // nothing stays open over a session
    refreshActions();
  });

  editor_->setEditable(false);
  retranslate();
  refreshActions();
}

ProtocolsPage::~ProtocolsPage() = default;

void ProtocolsPage::placeActions(int columns) {
  if (columns == action_columns_) return;
  action_columns_ = columns;
  const std::array<QPushButton*, 4> buttons{use_template_, duplicate_, import_, export_};
  for (QPushButton* b : buttons) actions_->removeWidget(b);
  for (std::size_t i = 0; i < buttons.size(); ++i)
    actions_->addWidget(buttons[i], static_cast<int>(i) / columns, static_cast<int>(i) % columns);
}

void ProtocolsPage::updateMinimumWidths() {
  // The editor's column: its widest field (the form puts labels above fields where needed) and a
  // vertical scroll bar; the preview: wide enough for the charts' titles, axes and legend.
  scroll_->setMinimumWidth(editor_->minimumSizeHint().width() +
                           scroll_->style()->pixelMetric(QStyle::PM_ScrollBarExtent) + 2 * scroll_->frameWidth());
  // The actions side by side where two fit, else one under the other.
  int widest = 0;
  for (QPushButton* b : {use_template_, duplicate_, import_, export_}) widest = std::max(widest, b->sizeHint().width());
  QWidget* left = split_->widget(0);
  const int margins = left->layout()->contentsMargins().left() + left->layout()->contentsMargins().right();
  placeActions(left->width() - margins >= 2 * widest + actions_->horizontalSpacing() ? 2 : 1);
}

void ProtocolsPage::fitColumns() {
  if (user_sized_) return;
  const int handles = 2 * split_->handleWidth();
  const int avail = split_->width() - handles;
  if (avail <= 0) return;
  const int left_min = split_->widget(0)->minimumSizeHint().width();
  const int editor_min = split_->widget(1)->minimumSizeHint().width();
  const int preview_min = preview_->minimumSizeHint().width();
  // The list about a fifth (at most 480 px), the editor half of the rest up to 860 px (wider
  // fields help no one), the preview the rest: its charts gain from every pixel.
  int left = std::clamp(avail / 5, left_min, std::max(left_min, 480));
  int editor = std::clamp((avail - left) / 2, editor_min, std::max(editor_min, 860));
  if (avail - left - editor < preview_min) {  // small window: the list gives first, then the editor
    left = std::max(left_min, avail - editor - preview_min);
    editor = std::max(editor_min, avail - left - preview_min);
  }
  split_->setSizes({left, editor, std::max(preview_min, avail - left - editor)});
}

void ProtocolsPage::resizeEvent(QResizeEvent* e) {
  StationPage::resizeEvent(e);
  fitColumns();
  updateMinimumWidths();
}

void ProtocolsPage::showEvent(QShowEvent* e) {
  StationPage::showEvent(e);
  updateMinimumWidths();
  fitColumns();
}

QString ProtocolsPage::title() const { return tr("Protocols"); }

void ProtocolsPage::retranslate() {
  use_template_->setText(tr("New from template"));
  use_template_->setToolTip(tr("A new protocol that starts as the selected template"));
  duplicate_->setText(tr("Duplicate"));
  duplicate_->setToolTip(tr("A new protocol that starts as the one shown (stored protocols are never changed)"));
  import_->setText(tr("Import JSON…"));
  export_->setText(tr("Export JSON…"));
  patient_box_->setTitle(tr("Patient"));
  assign_->setText(tr("Assign to patient"));
  unassign_->setText(tr("Unassign"));
  save_->setText(tr("Save protocol"));
  unsaved_->retranslate();
  model_->retranslate();
  editor_->retranslate();
  preview_->retranslate();
  updateMinimumWidths();  // the texts' widths changed (French is longer)
  switch (draft_) {
    case Draft::Nothing:
      draft_label_->setText(tr("Choose a template or a stored protocol."));
      break;
    case Draft::Template:
      draft_label_->setText(tr("Template %1 (read-only): “New from template” makes a protocol of it.").arg(draft_id_));
      break;
    case Draft::Stored:
      draft_label_->setText(tr("Stored protocol %1 (read-only): “Duplicate” makes a changed copy.").arg(draft_id_));
      break;
    case Draft::New:
      draft_label_->setText(tr("New protocol, not saved yet."));
      break;
  }
  refreshPatient();
  refreshActions();
}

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

bool ProtocolsPage::requestLeave(std::function<void()> proceed) {
  if (!hasUnsavedChanges()) return true;
  unsaved_->ask(unsavedWhat(), std::move(proceed));
  return false;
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

void ProtocolsPage::assign() {
  if (!station().actor() || !station().currentPatient() || draft_ != Draft::Stored) return;
  try {
    service_.assign(*station().actor(), *station().currentPatient(), draft_id_.toStdString());
    showStatus(true,
               tr("Assigned %1 to patient %2.")
                   .arg(draft_id_, patient_row_ ? QString::fromStdString(patient_row_->data.identifier) : QString()));
  } catch (const std::exception& e) {
    showStatus(false, tr("Not assigned: %1").arg(describe(e)));
  }
  refreshPatient();
}

void ProtocolsPage::unassign() {
  QListWidgetItem* item = assigned_->currentItem();
  if (!station().actor() || !station().currentPatient() || item == nullptr) return;
  const QString id = item->data(Qt::UserRole).toString();
  try {
    service_.unassign(*station().actor(), *station().currentPatient(), id.toStdString());
    showStatus(true, tr("Protocol %1 is no longer assigned.").arg(id));
  } catch (const std::exception& e) {
    showStatus(false, describe(e));
  }
  refreshPatient();
}

void ProtocolsPage::refreshPatient() {
  patient_row_.reset();
  patient_range_ = {};
  assigned_->clear();
  const auto id = station().currentPatient();
  if (!id || !station().actor()) {
    patient_->setText(tr("No patient chosen (patients screen): protocols are checked against the device only."));
  } else {
    try {
      patient_row_ = service_.patient(*station().actor(), *id);
      patient_range_ = patientRangeOf(*patient_row_);
      QStringList ranges;
      const QLocale l;
      for (int j = 0; j < kJoints; ++j)
        if (const auto& r = patient_row_->data.prescribed_range[static_cast<size_t>(j)])
          ranges << tr("%1 %2° to %3°")
                        .arg(jointLabel(j), l.toString(radToDeg(r->min_rad), 'f', 1),
                             l.toString(radToDeg(r->max_rad), 'f', 1));
      patient_->setText(tr("%1 (%2). Prescribed range: %3.")
                            .arg(QString::fromStdString(patient_row_->data.name),
                                 QString::fromStdString(patient_row_->data.identifier),
                                 ranges.isEmpty() ? tr("none (device limits)") : ranges.join(QStringLiteral(", "))));
      for (const auto& a : service_.assigned(*station().actor(), *id)) {
        auto* item = new QListWidgetItem(QStringLiteral("%1 — %2").arg(QString::fromStdString(a.protocol_id),
                                                                       QString::fromStdString(a.protocol_name)),
                                         assigned_);
        item->setData(Qt::UserRole, QString::fromStdString(a.protocol_id));
      }
    } catch (const std::exception& e) {
      patient_row_.reset();
      patient_->setText(describe(e));
    }
  }
  revalidate();
  refreshActions();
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

void ProtocolsPage::tour(TourCamera& camera) {
  activated();
  selectRow(0);
  camera.shoot(QStringLiteral("protocols"));
  // A new protocol from the elbow template with the elbow's maximum beyond the device's limit:
  // the field is marked with the CLI's message and the preview shows what was asked.
  int elbow = -1;
  for (int r = 0; r < model_->rowCount(); ++r)
    if (model_->entry(r).kind == ProtocolListModel::Kind::Template &&
        model_->entry(r).id == QLatin1String("elbow-gentle-cpm"))
      elbow = r;
  if (elbow < 0) return;
  selectRow(elbow);
  startNew(model_->templateAt(elbow)->prescription, false);
  if (auto* max = qobject_cast<SiSpinBox*>(editor_->input("joints.elbow.max_rad"))) max->setValue(120.0);
  camera.shoot(QStringLiteral("protocols-editor"));
  discardDraft();  // a look, not work: the tour goes on to the next screen
}

}  // namespace ulel::app
