#include "gui/patients/patients_page.hpp"

#include <QCheckBox>
#include <QDate>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QStyle>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>

#include "access/access_control.hpp"
#include "gui/patients/compact_header_view.hpp"
#include "gui/patients/field_message.hpp"
#include "gui/patients/patient_editor.hpp"
#include "gui/patients/patient_filter_proxy.hpp"
#include "gui/patients/patient_table_model.hpp"
#include "gui/patients/trend_cell_delegate.hpp"
#include "gui/station.hpp"
#include "gui/unsaved_banner.hpp"
#include "text/error_text.hpp"

namespace ulel::app {

PatientsPage::PatientsPage(Station& station, QWidget* parent) : UnsavedEditsPage(station, parent) {
  setObjectName(QStringLiteral("patients"));
  auto* layout = new QVBoxLayout(this);
  unsaved_ = new UnsavedBanner([this] { return editor_->save(); }, [this] { editor_->discardChanges(); }, this);
  layout->addWidget(unsaved_);
  splitter_ = new QSplitter(Qt::Horizontal, this);
  splitter_->setObjectName(QStringLiteral("patientsSplitter"));
  splitter_->setChildrenCollapsible(false);

  auto* list_side = new QWidget(splitter_);
  auto* lv = new QVBoxLayout(list_side);
  lv->setContentsMargins(0, 0, 0, 0);
  heading_ = new QLabel(list_side);
  QFont f = heading_->font();
  f.setBold(true);
  f.setPointSizeF(f.pointSizeF() * 1.3);
  heading_->setFont(f);
  lv->addWidget(heading_);
  auto* tools = new QHBoxLayout();
  search_ = new QLineEdit(list_side);
  search_->setObjectName(QStringLiteral("patientSearch"));
  search_->setClearButtonEnabled(true);
  search_->setMinimumHeight(36);
  show_archived_ = new QCheckBox(list_side);
  show_archived_->setObjectName(QStringLiteral("showArchived"));
  new_patient_ = new QPushButton(list_side);
  new_patient_->setObjectName(QStringLiteral("newPatientButton"));
  new_patient_->setIcon(style()->standardIcon(QStyle::SP_FileIcon));
  new_patient_->setMinimumHeight(40);
  tools->addWidget(search_, 1);
  tools->addWidget(show_archived_);
  tools->addWidget(new_patient_);
  lv->addLayout(tools);

  model_ = new PatientTableModel(this);
  proxy_ = new PatientFilterProxy(this);
  proxy_->setSourceModel(model_);
  table_ = new QTableView(list_side);
  table_->setObjectName(QStringLiteral("patientTable"));
  table_->setHorizontalHeader(new CompactHeaderView(table_));
  table_->setModel(proxy_);
  table_->setSortingEnabled(true);
  table_->sortByColumn(PatientTableModel::Identifier, Qt::AscendingOrder);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setAlternatingRowColors(true);
  table_->setWordWrap(false);
  table_->verticalHeader()->setVisible(false);
  // Two lines in a trend cell (the RTE's, the MCV's): rows as tall as the delegate needs.
  auto* trends = new TrendCellDelegate(table_);
  for (const int c : {PatientTableModel::ShoulderTrend, PatientTableModel::ElbowTrend, PatientTableModel::WristTrend})
    table_->setItemDelegateForColumn(c, trends);
  table_->verticalHeader()->setDefaultSectionSize(
      std::max(32, 2 * std::max(table_->fontMetrics().height(), TrendCellDelegate::kIconSide) + 6));
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setSectionResizeMode(PatientTableModel::Name, QHeaderView::Stretch);
  table_->horizontalHeader()->setHighlightSections(false);
  lv->addWidget(table_, 1);
  list_message_ = new FieldMessage(QStringLiteral("patientListError"), list_side);
  lv->addWidget(list_message_);
  count_ = new QLabel(list_side);
  count_->setObjectName(QStringLiteral("patientCount"));
  lv->addWidget(count_);

  auto* scroll = new QScrollArea(splitter_);
  scroll->setObjectName(QStringLiteral("patientEditorScroll"));
  scroll->setWidgetResizable(true);
  // A scroll bar only where the form does not fit (a small window, many messages): see eventFilter.
  scroll->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll_ = scroll;
  scroll->setFrameShape(QFrame::NoFrame);
  editor_ = new PatientEditor(station, scroll);
  scroll->setWidget(editor_);
  scroll->setMinimumWidth(380);
  splitter_->addWidget(list_side);
  splitter_->addWidget(scroll);
  // A wider window widens the list (its columns), the form keeps its width.
  splitter_->setStretchFactor(0, 1);
  splitter_->setStretchFactor(1, 0);
  layout->addWidget(splitter_);
  editor_->installEventFilter(this);
  scroll->viewport()->installEventFilter(this);

  connect(search_, &QLineEdit::textChanged, this, [this](const QString& text) {
    proxy_->setSearchText(text);
    updateCount();
  });
  connect(show_archived_, &QCheckBox::toggled, this, [this] { refresh(); });
  connect(new_patient_, &QPushButton::clicked, this, [this] {
    if (editor_->hasUnsavedChanges()) {
      unsaved_->ask(unsavedWhat(), [this] { new_patient_->click(); });
      return;
    }
    {
      const QSignalBlocker block(table_->selectionModel());
      table_->clearSelection();
    }
    editor_->startNew();
  });
  connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] { onSelectionChanged(); });
  connect(editor_, &PatientEditor::patientChanged, this, [this](std::int64_t id) {
    refresh();
    selectPatient(id);
  });
  connect(&station, &Station::currentPatientChanged, this, [this] {
    const auto id = this->station().currentPatient();
    if (id != editor_->patientId()) selectPatient(id);
  });
  connect(&station, &Station::loggingOff, this, [this](LogOffReason reason) { discardAtLogOff(reason); });
  connect(&station, &Station::actorChanged, this, [this] {
    unsaved_->dismiss();
    editor_->showNone();
    refresh();
  });
  refresh();
}

bool PatientsPage::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::LayoutRequest || event->type() == QEvent::Resize) {
    const bool fits = editor_->minimumSizeHint().height() <= scroll_->height();
    scroll_->setVerticalScrollBarPolicy(fits ? Qt::ScrollBarAlwaysOff : Qt::ScrollBarAlwaysOn);
  }
  return StationPage::eventFilter(watched, event);
}

QString PatientsPage::title() const { return tr("Patients"); }

void PatientsPage::retranslate() {
  heading_->setText(tr("Patients"));
  unsaved_->retranslate();
  search_->setPlaceholderText(tr("Search by ID or name"));
  search_->setAccessibleName(tr("Search patients by ID or name"));
  show_archived_->setText(tr("Show archived"));
  show_archived_->setToolTip(tr("Also list archived patients (marked \"archived\")"));
  new_patient_->setText(tr("New patient"));
  model_->retranslate();
  editor_->retranslate();
  updateCount();
}

void PatientsPage::activated() { refresh(); }

void PatientsPage::refresh() {
  list_message_->clear();
  const auto& actor = station().actor();
  if (!actor) {
    model_->setPatients({});
    updateCount();
    return;
  }
  try {
    model_->setPatients(station().services().patients().overview(
        *actor, show_archived_->isChecked() ? PatientFilter::All : PatientFilter::Active));
  } catch (const AccessError& e) {
    model_->setPatients({});
    list_message_->setMessage(QString::fromUtf8(e.what()));
  } catch (const DatabaseError& e) {
    model_->setPatients({});
    list_message_->setMessage(errorText(e));
  }
  updateCount();
  // The reset cleared the selection: put it back on the patient in the editor, if listed.
  const auto shown = editor_->patientId();
  if (shown && model_->rowOf(*shown)) {
    selectPatient(shown);
  } else if (shown && !editor_->isNew()) {
    editor_->showNone();  // archived while "Show archived" is off: no longer listed
    station().setCurrentPatient(std::nullopt);
  }
}

void PatientsPage::selectPatient(std::optional<std::int64_t> id) {
  const auto row = id ? model_->rowOf(*id) : std::nullopt;
  const QModelIndex index = row ? proxy_->mapFromSource(model_->index(*row, 0)) : QModelIndex();
  selecting_ = true;
  if (index.isValid()) {
    table_->selectionModel()->select(index, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    table_->selectionModel()->setCurrentIndex(index, QItemSelectionModel::NoUpdate);
    table_->scrollTo(index);
  } else {
    table_->clearSelection();
  }
  selecting_ = false;
  if (row && editor_->patientId() != id) editor_->showPatient(*id);
  if (row) station().setCurrentPatient(id);
}

void PatientsPage::onSelectionChanged() {
  if (selecting_) return;
  const QModelIndexList rows = table_->selectionModel()->selectedRows();
  if (rows.isEmpty()) return;
  const std::int64_t id = rows.front().data(PatientTableModel::kPatientIdRole).toLongLong();
  if (id != editor_->patientId() && editor_->hasUnsavedChanges()) {
    // The selection goes back to the patient being edited; the chosen one follows a save or discard.
    const auto shown = editor_->patientId();
    selecting_ = true;
    const auto row = shown ? model_->rowOf(*shown) : std::nullopt;
    if (row) {
      const QModelIndex index = proxy_->mapFromSource(model_->index(*row, 0));
      table_->selectionModel()->select(index, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
      table_->selectionModel()->setCurrentIndex(index, QItemSelectionModel::NoUpdate);
    } else {
      table_->clearSelection();
    }
    selecting_ = false;
    unsaved_->ask(unsavedWhat(), [this, id] {
      if (editor_->patientId() != id) editor_->showPatient(id);
      selectPatient(id);
    });
    return;
  }
  editor_->showPatient(id);
  station().setCurrentPatient(id);
}

bool PatientsPage::hasUnsavedChanges() const { return editor_->hasUnsavedChanges(); }

QString PatientsPage::unsavedWhat() const {
  const QString id = editor_->shownIdentifier();
  if (editor_->isNew()) return id.isEmpty() ? tr("the new patient") : tr("the new patient %1").arg(id);
  return tr("the edits of patient %1").arg(id);
}

void PatientsPage::discardAtLogOff(LogOffReason reason) {
  unsaved_->dismiss();
  if (!editor_->hasUnsavedChanges() || !station().actor()) return;
  const std::string subject = editor_->isNew() ? "patient:new" : "patient:" + editor_->shownIdentifier().toStdString();
  station().recordDraftDiscard(reason, subject, "unsaved edits of the patient form");
  editor_->discardChanges();
}

void PatientsPage::updateCount() {
  const int shown = proxy_->rowCount();
  const int all = model_->rowCount();
  count_->setText(shown == all
                      ? tr("%n patient(s)", nullptr, all)
                      : tr("Matching the search: %1 of %2").arg(QLocale().toString(shown), QLocale().toString(all)));
}

void PatientsPage::tour(TourCamera& camera) {
  refresh();
  if (model_->rowCount() > 0) {
    camera.shoot(QStringLiteral("patients-list"));
    selectPatient(model_->patients().front().patient.id);
    camera.shoot(QStringLiteral("patients-editor"));
  } else {
    camera.shoot(QStringLiteral("patients-list"));
  }
  // An inline validation error: a new patient born in the future is refused under its field.
  new_patient_->click();
  const auto type = [this](const char* name, const QString& text) {
    if (auto* e = editor_->findChild<QLineEdit*>(QString::fromLatin1(name))) e->setText(text);
  };
  type("identifierEdit", QStringLiteral("TOUR-1"));
  type("nameEdit", tr("Example patient"));
  type("birthDateEdit", QDate::currentDate().addYears(1).toString(Qt::ISODate));
  (void)editor_->save();
  camera.shoot(QStringLiteral("patients-validation"));
  editor_->showNone();
  refresh();
}

}  // namespace ulel::app
