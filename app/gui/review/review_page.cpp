#include "gui/review/review_page.hpp"

// The page's layout, its patient picker and the report's and session's loading; the exports are in
// review_page_export.cpp, the notes and the summary in review_page_notes.cpp, the tour in review_page_tour.cpp.
#include <QComboBox>
#include <QDate>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QStyle>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include "gui/review/session_detail_view.hpp"
#include "gui/review/sessions_table_model.hpp"
#include "gui/review/trends_view.hpp"
#include "gui/station.hpp"
#include "text/error_text.hpp"
#include "ulel/error.hpp"

namespace ulel::app {
namespace {

QString whyFailed(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const CodedError& c) {
    return errorText(c);
  } catch (const std::exception& x) {
    return QString::fromUtf8(x.what());
  }
  return {};
}

}  // namespace

ReviewPage::ReviewPage(Station& station, QWidget* parent) : StationPage(station, parent) {
  setObjectName(QStringLiteral("review"));
  auto* layout = new QVBoxLayout(this);

  auto* bar = new QHBoxLayout();
  patient_label_ = new QLabel(this);
  patients_ = new QComboBox(this);
  patients_->setObjectName(QStringLiteral("reviewPatientPicker"));
  patients_->setMinimumWidth(320);
  patients_->setMinimumHeight(36);
  patient_label_->setBuddy(patients_);
  export_pdf_ = new QPushButton(this);
  export_pdf_->setObjectName(QStringLiteral("reviewExportPdfButton"));
  export_pdf_->setIcon(style()->standardIcon(QStyle::SP_FileIcon));
  export_csv_ = new QPushButton(this);
  export_csv_->setObjectName(QStringLiteral("reviewExportCsvButton"));
  export_csv_->setIcon(style()->standardIcon(QStyle::SP_DialogSaveButton));
  for (auto* b : {export_pdf_, export_csv_}) b->setMinimumHeight(36);
  bar->addWidget(patient_label_);
  bar->addWidget(patients_, 1);
  bar->addStretch(1);
  bar->addWidget(export_pdf_);
  bar->addWidget(export_csv_);
  layout->addLayout(bar);

  auto* status_bar = new QHBoxLayout();
  summary_ = new QLabel(this);
  summary_->setObjectName(QStringLiteral("reviewPatientSummary"));
  summary_->setWordWrap(true);
  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("reviewProgress"));
  progress_->setMaximumWidth(220);
  progress_->setVisible(false);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("reviewStatus"));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  status_bar->addWidget(summary_, 2);
  status_bar->addWidget(progress_);
  status_bar->addWidget(status_, 2);
  layout->addLayout(status_bar);

  tabs_ = new QTabWidget(this);
  tabs_->setObjectName(QStringLiteral("reviewTabs"));
  auto* scroll = new QScrollArea(tabs_);
  scroll->setWidgetResizable(true);
  trends_ = new TrendsView(scroll);
  scroll->setWidget(trends_);
  tabs_->addTab(scroll, QString());

  auto* sessions_tab = new QSplitter(Qt::Vertical, tabs_);
  auto* table_box = new QWidget(sessions_tab);
  auto* table_layout = new QVBoxLayout(table_box);
  table_layout->setContentsMargins(0, 0, 0, 0);
  model_ = new SessionsTableModel(this);
  table_ = new QTableView(table_box);
  table_->setObjectName(QStringLiteral("reviewSessionsTable"));
  table_->setModel(model_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->setVisible(false);
  table_->setAlternatingRowColors(true);
  open_session_ = new QPushButton(table_box);
  open_session_->setObjectName(QStringLiteral("reviewOpenSessionButton"));
  open_session_->setMinimumHeight(36);
  table_layout->addWidget(table_, 1);
  table_layout->addWidget(open_session_, 0, Qt::AlignLeft);
  auto* notes_box = new QWidget(sessions_tab);
  auto* notes_layout = new QVBoxLayout(notes_box);
  notes_layout->setContentsMargins(0, 0, 0, 0);
  notes_title_ = new QLabel(notes_box);
  notes_ = new QPlainTextEdit(notes_box);
  notes_->setObjectName(QStringLiteral("reviewPatientNotes"));
  notes_->setReadOnly(true);
  notes_layout->addWidget(notes_title_);
  notes_layout->addWidget(notes_, 1);
  sessions_tab->addWidget(table_box);
  sessions_tab->addWidget(notes_box);
  sessions_tab->setStretchFactor(0, 4);
  sessions_tab->setStretchFactor(1, 1);
  tabs_->addTab(sessions_tab, QString());

  detail_ = new SessionDetailView(tabs_);
  detail_->setObjectName(QStringLiteral("reviewSessionDetail"));
  tabs_->addTab(detail_, QString());
  layout->addWidget(tabs_, 1);

  connect(patients_, &QComboBox::activated, this, [this](int index) {
    const QVariant id = patients_->itemData(index);
    if (id.isValid()) this->station().setCurrentPatient(id.toLongLong());  // the other pages follow too
  });
  connect(&this->station(), &Station::currentPatientChanged, this, [this] {
    refreshPatients();
    const auto id = this->station().currentPatient();
    if (id && id != shown_patient_ && isVisible()) showPatient(*id);
  });
  connect(&this->station(), &Station::activeSessionChanged, this, [this] { updateActions(); });
  connect(&this->station(), &Station::actorChanged, this, [this] { updateActions(); });
  connect(table_, &QTableView::doubleClicked, this, [this](const QModelIndex& index) {
    openSession(model_->data(model_->index(index.row(), SessionsTableModel::Date), Qt::UserRole).toLongLong());
  });
  connect(open_session_, &QPushButton::clicked, this, [this] {
    const QModelIndex index = table_->currentIndex();
    if (index.isValid())
      openSession(model_->data(model_->index(index.row(), SessionsTableModel::Date), Qt::UserRole).toLongLong());
  });
  connect(table_->selectionModel(), &QItemSelectionModel::currentChanged, this, [this] { updateActions(); });
  connect(model_, &QAbstractItemModel::modelReset, this, [this] { updateActions(); });

  connect(export_pdf_, &QPushButton::clicked, this, [this] {
    if (!shown_) return;
    const QString name = QStringLiteral("progress-report-%1-%2.pdf")
                             .arg(QString::fromStdString(shown_->progress.patient.data.identifier),
                                  QDate::currentDate().toString(Qt::ISODate));
    askForFile(QStringLiteral("reviewPdfFileDialog"), tr("Export the progress report as PDF"),
               tr("PDF documents (*.pdf)"), name, &ReviewPage::exportPdf);
  });
  connect(export_csv_, &QPushButton::clicked, this, [this] {
    if (!shown_) return;
    const QString name =
        QStringLiteral("sessions-%1.csv").arg(QString::fromStdString(shown_->progress.patient.data.identifier));
    askForFile(QStringLiteral("reviewCsvFileDialog"), tr("Export the sessions table as CSV"), tr("CSV files (*.csv)"),
               name, &ReviewPage::exportSessionsCsv);
  });
  connect(detail_, &SessionDetailView::exportSeriesRequested, this, [this] {
    if (!detail_->detail()) return;
    askForFile(QStringLiteral("reviewSeriesCsvFileDialog"), tr("Export the session's series as CSV"),
               tr("CSV files (*.csv)"), QStringLiteral("session-%1-series.csv").arg(detail_->detail()->record.id),
               &ReviewPage::exportSeriesCsv);
  });

  connect(&report_load_, &QFutureWatcher<report::ReportData>::finished, this, [this] {
    loading_ = false;
    setBusy(false);
    try {
      report::ReportData loaded = report_load_.result();
      shown_patient_ = loaded.progress.patient.id;
      model_->setReport(loaded.progress);
      trends_->setReport(loaded.progress);
      shown_ = std::move(loaded);
      showNotes();
      showSummary();
      showStatus({}, false);
      Q_EMIT trendsShown(*shown_patient_);
    } catch (...) {
      showStatus(tr("The report could not be read: %1").arg(whyFailed(std::current_exception())), true);
    }
    updateActions();
  });
  connect(&detail_load_, &QFutureWatcher<SessionDetail>::finished, this, [this] {
    setBusy(false);
    try {
      SessionDetail d = detail_load_.result();
      const std::int64_t id = d.record.id;
      detail_->setDetail(std::move(d));
      tabs_->setCurrentWidget(detail_);
      showStatus({}, false);
      Q_EMIT sessionDetailShown(id);
    } catch (...) {
      showStatus(tr("The session could not be read: %1").arg(whyFailed(std::current_exception())), true);
    }
  });

  retranslate();
  updateActions();
}

ReviewPage::~ReviewPage() {
  report_load_.waitForFinished();
  detail_load_.waitForFinished();
  file_write_.waitForFinished();
}

void ReviewPage::retranslate() {
  patient_label_->setText(tr("&Patient:"));
  patients_->setToolTip(tr("The patient whose progress is shown (also the station's current patient)."));
  export_pdf_->setText(tr("Export PDF report…"));
  export_csv_->setText(tr("Export sessions CSV…"));
  open_session_->setText(tr("Open session detail"));
  tabs_->setTabText(0, tr("Trends"));
  tabs_->setTabText(1, tr("Sessions"));
  tabs_->setTabText(2, tr("Session detail"));
  notes_title_->setText(tr("Therapist's notes"));
  showNotes();
  model_->retranslate();
  if (shown_) {
    trends_->setReport(shown_->progress);  // chart titles, legends and date formats in the new language
    showSummary();
  } else {
    summary_->setText(tr("No patient chosen."));
  }
  refreshPatients();
  updateActions();
}

void ReviewPage::activated() {
  refreshPatients();
  const auto id = station().currentPatient();
  if (id) {
    showPatient(*id);  // re-read: a session may have ended since
  } else if (patients_->count() > 0 && !shown_patient_) {
    showPatient(patients_->itemData(0).toLongLong());
  }
}

bool ReviewPage::mayViewReports(QString* why) const {
  const auto& actor = station().actor();
  if (!actor) {
    *why = tr("Log in to see progress reports.");
    return false;
  }
  try {
    station().services().reports().requireMayView(*actor);
    return true;
  } catch (const AccessError& e) {
    *why = QString::fromUtf8(e.what());
    return false;
  }
}

void ReviewPage::refreshPatients() {
  const QSignalBlocker block(patients_);
  patients_->clear();
  std::vector<PatientRecord> list;
  try {
    if (const auto& actor = station().actor()) list = station().services().reports().patients(*actor);
  } catch (const std::exception& e) {
    showStatus(tr("The patients could not be read: %1").arg(QString::fromUtf8(e.what())), true);
  }
  for (const auto& p : list) {
    QString text =
        QStringLiteral("%1 — %2").arg(QString::fromStdString(p.data.identifier), QString::fromStdString(p.data.name));
    if (p.archived()) text += QLatin1Char(' ') + tr("(archived)");
    patients_->addItem(text, QVariant::fromValue<qlonglong>(p.id));
  }
  const auto wanted = shown_patient_ ? shown_patient_ : station().currentPatient();
  if (wanted) patients_->setCurrentIndex(patients_->findData(QVariant::fromValue<qlonglong>(*wanted)));
}

void ReviewPage::showPatient(std::int64_t patient_id) {
  QString why;
  if (!mayViewReports(&why)) {
    showStatus(why, true);
    return;
  }
  loading_ = true;
  ++generation_;
  setBusy(true, tr("Reading the report…"));
  report_load_.setFuture(
      QtConcurrent::run(station().services().reports().reportLoader(*station().actor(), patient_id)));
  const int index = patients_->findData(QVariant::fromValue<qlonglong>(patient_id));
  if (index >= 0) patients_->setCurrentIndex(index);
  updateActions();
}

void ReviewPage::openSession(std::int64_t session_id) {
  QString why;
  if (!mayViewReports(&why)) {
    showStatus(why, true);
    return;
  }
  setBusy(true, tr("Reading the session's series…"));
  detail_load_.setFuture(
      QtConcurrent::run(station().services().reports().sessionDetailLoader(*station().actor(), session_id)));
}

void ReviewPage::setBusy(bool busy, const QString& status) {
  if (busy) {
    progress_->setRange(0, 0);  // busy indicator
    progress_->setVisible(true);
    showStatus(status, false);
  } else if (!exporting_) {
    progress_->setVisible(false);
  }
}

void ReviewPage::showStatus(const QString& text, bool error) {
  // An error also says so in words and with an icon-like prefix: colour never alone.
  status_->setText(error && !text.isEmpty() ? QStringLiteral("⚠ ") + text : text);
  status_->setStyleSheet(error ? QStringLiteral("color: #b71c1c;") : QString());
}

void ReviewPage::updateActions() {
  const bool running = station().activeSession() != nullptr;
  const bool can_export = shown_.has_value() && !exporting_ && !running;
  export_pdf_->setEnabled(can_export);
  export_csv_->setEnabled(can_export);
  const QString while_running = tr("Exports wait until the running session has ended.");
  export_pdf_->setToolTip(running ? while_running
                                  : tr("The clinic's progress report: patient, sessions, trends, notes."));
  export_csv_->setToolTip(running ? while_running : tr("One row per session, machine-readable."));
  open_session_->setEnabled(table_->currentIndex().isValid());
}

}  // namespace ulel::app
