#include "gui/session/session_page.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QStyle>
#include <QTableWidget>
#include <QtConcurrent>

#include "gui/session/robot_precheck.hpp"
#include "ulel/sim/spasm_injection.hpp"

namespace ulel::app {

namespace {

QIcon statusIcon(const QWidget* w, PreCheckItem::Status s) {
  switch (s) {
    case PreCheckItem::Status::Passed:
      return w->style()->standardIcon(QStyle::SP_DialogApplyButton);
    case PreCheckItem::Status::Failed:
      return w->style()->standardIcon(QStyle::SP_MessageBoxCritical);
    case PreCheckItem::Status::Pending:
      break;
  }
  return w->style()->standardIcon(QStyle::SP_BrowserReload);
}

}  // namespace

void SessionPage::runPreCheck() {
  if (service() || robotStarting()) return;
  markField(SessionField::None);
  QString robot_error;
  SessionRequest r = request(&robot_error);
  precheck_ = checkSessionRequest(station().database(), station().actor(), r);
  markField(precheck_.field);
  if (robotChosen()) {
    if (!robot_error.isEmpty()) {
      precheck_.backend = {PreCheckItem::Status::Failed, tr("The station's robot settings: %1").arg(robot_error)};
    } else if (robot_check_running_ || !robot_report_) {
      precheck_.drives = pendingDriveRows();
    } else {
      precheck_.drives = driveRows(*robot_report_);
      if (const auto* can = std::get_if<CanRobotBackend>(&r.backend); can != nullptr && !precheck_.drives.empty())
        precheck_.drives.push_back({tr("Referencing"), referenceItem(*robot_report_, can->confirm_reference_pose,
                                                                     can->can.robot.reference_pose_rad)});
      // The bus is free (the row is still pending): the robot check decides it.
      if (precheck_.backend.status == PreCheckItem::Status::Pending) precheck_.backend = robotItem(*robot_report_);
    }
  }
  // The simulated spasms (their own parser, the CLI's --spasm).
  const QStringList specs = robotChosen() ? QStringList() : spasms_->text().split(QLatin1Char(' '), Qt::SkipEmptyParts);
  if (!specs.isEmpty() && precheck_.range.passed()) {
    try {
      sim::SpasmSchedule schedule;
      for (const QString& s : specs) schedule.add(sim::parseSpasm(s.toStdString()));
    } catch (const std::invalid_argument& e) {
      precheck_.range = {PreCheckItem::Status::Failed, tr("Simulated spasms: %1").arg(QString::fromUtf8(e.what()))};
    }
  }
  // The database's health from the last check (activated() starts one: it reads the whole file).
  precheck_.database = db_check_running_ || !db_checked_
                           ? PreCheckItem{PreCheckItem::Status::Pending, tr("Checking the database…")}
                           : databaseItem(db_problem_);
  showPreCheck();
  refreshButtons();
}

void SessionPage::startDatabaseCheck() {
  // PRAGMA quick_check reads the whole file: a worker thread with its own connection.
  if (db_check_running_) {
    db_check_again_ = true;
    return;
  }
  db_check_running_ = true;
  precheck_.database = {PreCheckItem::Status::Pending, tr("Checking the database…")};
  auto* watcher = new QFutureWatcher<std::optional<std::string>>(this);
  connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher] {
    db_problem_ = watcher->result();
    db_checked_ = true;
    db_check_running_ = false;
    watcher->deleteLater();
    if (db_check_again_) {
      db_check_again_ = false;
      startDatabaseCheck();
    }
    if (!service()) precheck_.database = databaseItem(db_problem_);
    showPreCheck();
    refreshButtons();
  });
  watcher->setFuture(QtConcurrent::run(&databaseProblem, station().database().path()));
}

void SessionPage::showPreCheck() {
  precheck_list_->clear();
  std::vector<std::pair<QString, const PreCheckItem*>> list = {{tr("Access"), &precheck_.access},
                                                               {tr("Range"), &precheck_.range},
                                                               {tr("Duration"), &precheck_.duration},
                                                               {tr("Robot"), &precheck_.backend}};
  // The real robot's drives right after the robot's row, then their referencing (PreCheck::drives).
  for (const auto& d : precheck_.drives) list.emplace_back(d.name, &d.item);
  list.emplace_back(tr("Database"), &precheck_.database);
  for (const auto& [name, item] : list) {
    const QString state = item->status == PreCheckItem::Status::Passed   ? tr("OK")
                          : item->status == PreCheckItem::Status::Failed ? tr("NOT READY")
                                                                         : tr("checking");
    auto* it = new QListWidgetItem(statusIcon(this, item->status),
                                   tr("%1 — %2: %3").arg(name, state, item->text.isEmpty() ? tr("…") : item->text),
                                   precheck_list_);
    it->setData(Qt::UserRole, static_cast<int>(item->status));
  }
}

}  // namespace ulel::app
