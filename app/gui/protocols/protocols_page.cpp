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
}  // namespace

ProtocolsPage::ProtocolsPage(Station& station, QWidget* parent)
    : UnsavedEditsPage(station, parent), service_(station.database(), station.access()) {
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

}  // namespace ulel::app
