#include "gui/shell/audit_page.hpp"

#include <QCoreApplication>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QStyle>
#include <QTableView>
#include <QThread>
#include <QVBoxLayout>
#include <memory>

#include "gui/page_widgets.hpp"
#include "gui/shell/audit_model.hpp"
#include "gui/shell/shell_text.hpp"
#include "gui/shell/station_worker.hpp"
#include "gui/station.hpp"
#include "text/enum_text.hpp"

namespace ulel::app {

AuditPage::AuditPage(Station& station, QWidget* parent) : StationPage(station, parent) {
  setObjectName(QStringLiteral("audit"));
  model_ = new AuditModel(this);
  worker_ = new StationWorker(station.databasePath(), PasswordCost::Interactive, this);
  auto* layout = new QVBoxLayout(this);
  heading_ = makePageHeading(this);
  table_ = makeRecordTable(this, QStringLiteral("auditTable"), model_, /*multi_select=*/true);
  auto* buttons = new QHBoxLayout();
  refresh_ = new QPushButton(this);
  refresh_->setObjectName(QStringLiteral("auditRefreshButton"));
  refresh_->setMinimumHeight(40);
  verify_ = new QPushButton(this);
  verify_->setObjectName(QStringLiteral("auditVerifyButton"));
  verify_->setMinimumHeight(40);
  buttons->addWidget(refresh_);
  buttons->addWidget(verify_);
  buttons->addStretch(1);
  auto* verdict_row = new QHBoxLayout();
  verdict_icon_ = new QLabel(this);
  verdict_icon_->setVisible(false);
  verdict_ = new QLabel(this);
  verdict_->setObjectName(QStringLiteral("auditVerdict"));
  verdict_->setWordWrap(true);
  verdict_->setTextInteractionFlags(Qt::TextSelectableByMouse);  // the head hash is to be copied elsewhere
  verdict_row->addWidget(verdict_icon_, 0, Qt::AlignTop);
  verdict_row->addWidget(verdict_, 1);
  busy_bar_ = new QProgressBar(this);
  busy_bar_->setObjectName(QStringLiteral("auditBusy"));
  busy_bar_->setRange(0, 0);
  busy_bar_->setTextVisible(false);
  busy_bar_->setVisible(false);
  layout->addWidget(heading_);
  layout->addWidget(table_, 1);
  layout->addLayout(buttons);
  layout->addLayout(verdict_row);
  layout->addWidget(busy_bar_);

  connect(refresh_, &QPushButton::clicked, this, &AuditPage::reload);
  connect(verify_, &QPushButton::clicked, this, &AuditPage::verify);
  connect(worker_, &StationWorker::busyChanged, this, [this](bool busy) {
    busy_bar_->setVisible(busy);
    refresh_->setEnabled(!busy);
    verify_->setEnabled(!busy);
  });
  connect(&station, &Station::actorChanged, this, [this] {
    if (this->station().actor()) return;
    model_->setRows({});  // nothing stays on screen after a log-off
    verdict_->clear();
    verdict_icon_->setVisible(false);
  });
}

QString AuditPage::title() const { return tr("Audit trail"); }
bool AuditPage::busy() const { return worker_->busy(); }
QString AuditPage::verdict() const { return verdict_->text(); }

void AuditPage::retranslate() {
  heading_->setText(tr("Audit trail"));
  refresh_->setText(tr("Refresh"));
  verify_->setText(tr("Verify the hash chain"));
  verify_->setToolTip(tr("Recomputes every row's hash, as `ulel audit verify` does."));
  model_->retranslate();
}

void AuditPage::reload() {
  const auto& actor = station().actor();
  if (!actor) return;
  if (worker_->busy()) {
    reload_pending_ = true;
    return;
  }
  const Actor by = *actor;
  auto rows = std::make_shared<std::vector<AuditEntry>>();
  worker_->run([by, rows](StationServices& services) { *rows = services.audit().list(by); },
               [this, rows](std::exception_ptr error) {
                 if (error) {
                   model_->setRows({});
                   verdict_->setText(ShellText::errorMessage(error));
                 } else {
                   model_->setRows(std::move(*rows));
                   table_->resizeColumnsToContents();
                   table_->scrollToBottom();  // the newest rows
                 }
                 if (reload_pending_) {
                   reload_pending_ = false;
                   reload();
                 }
               });
}

void AuditPage::verify() {
  const auto& actor = station().actor();
  if (!actor || worker_->busy()) return;
  const Actor by = *actor;
  auto result = std::make_shared<AuditVerification>();
  worker_->run(
      [by, result](StationServices& services) { *result = services.audit().verify(by); },
      [this, result](std::exception_ptr error) {
        const bool intact = !error && result->intact();
        QString text;
        if (error) {
          text = ShellText::errorMessage(error);
        } else if (intact) {
          text = tr("audit trail intact: %1 entries, chain head %2")
                     .arg(result->entries)
                     .arg(QString::fromStdString(result->head_hash));
        } else {
          text =
              tr("audit trail TAMPERED: %1 problem(s) in %2 entries").arg(result->problems.size()).arg(result->entries);
          for (const auto& p : result->problems)
            text += QStringLiteral("\n") + tr("%1 at row %2: %3")
                                               .arg(auditProblemText(p.kind))
                                               .arg(p.row_id)
                                               .arg(QString::fromStdString(p.description));
        }
        verdict_->setText(text);
        verdict_->setStyleSheet(intact ? QString() : QStringLiteral("color: #b71c1c;"));
        verdict_icon_->setPixmap(
            style()
                ->standardIcon(intact ? QStyle::SP_DialogApplyButton : QStyle::SP_MessageBoxCritical)
                .pixmap(24, 24));
        verdict_icon_->setVisible(true);
      });
}

void AuditPage::tour(TourCamera& camera) {
  auto settle = [this] {
    while (worker_->busy()) {
      QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
      QThread::msleep(5);
    }
  };
  settle();  // the list activated() started
  verify();
  settle();
  camera.shoot(objectName());
}

}  // namespace ulel::app
