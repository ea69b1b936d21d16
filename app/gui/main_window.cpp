#include "gui/main_window.hpp"

#include <algorithm>

#include <QApplication>
#include <QEvent>
#include <QHBoxLayout>
#include <QKeySequence>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QShortcut>
#include <QStackedWidget>
#include <QStyle>
#include <QVBoxLayout>

#include "gui/station.hpp"
#include "gui/station_page.hpp"

namespace ulel::app {

namespace {
constexpr int kTouchTarget_px = 48;  // minimum height of a control a gloved finger presses
}

MainWindow::MainWindow(Station& station, QWidget* parent) : QMainWindow(parent), station_(station) {
  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);

  auto* header = new QWidget(central);
  header->setObjectName(QStringLiteral("headerBar"));
  auto* header_layout = new QHBoxLayout(header);
  product_ = new QLabel(header);
  product_->setObjectName(QStringLiteral("productName"));
  QFont f = product_->font();
  f.setBold(true);
  f.setPointSizeF(f.pointSizeF() * 1.3);
  product_->setFont(f);
  therapist_ = new QLabel(header);
  therapist_->setObjectName(QStringLiteral("therapistName"));
  log_off_ = new QPushButton(header);
  log_off_->setObjectName(QStringLiteral("logOffButton"));
  log_off_->setMinimumHeight(kTouchTarget_px);
  estop_ = new QPushButton(header);
  estop_->setObjectName(QStringLiteral("emergencyStopButton"));
  estop_->setIcon(style()->standardIcon(QStyle::SP_BrowserStop));
  estop_->setIconSize(QSize(32, 32));
  estop_->setMinimumSize(220, 64);
  // Red, but it also says what it is and carries the stop icon: colour never carries meaning alone.
  estop_->setStyleSheet(QStringLiteral(
      "QPushButton#emergencyStopButton { background: #c62828; color: white; font-weight: bold; font-size: 16pt;"
      " border: 3px solid #7f0000; border-radius: 8px; padding: 4px 16px; }"
      "QPushButton#emergencyStopButton:pressed { background: #7f0000; }"));
  estop_->setVisible(false);
  header_layout->addWidget(product_);
  header_layout->addStretch(1);
  header_layout->addWidget(therapist_);
  header_layout->addWidget(log_off_);
  header_layout->addWidget(estop_);
  layout->addWidget(header);

  screens_ = new QStackedWidget(central);
  workspace_ = new QWidget(screens_);
  auto* ws_layout = new QHBoxLayout(workspace_);
  navigation_ = new QListWidget(workspace_);
  navigation_->setObjectName(QStringLiteral("navigation"));
  navigation_->setStyleSheet(QStringLiteral("QListWidget::item { min-height: %1px; }").arg(kTouchTarget_px));
  page_stack_ = new QStackedWidget(workspace_);
  ws_layout->addWidget(navigation_);
  ws_layout->addWidget(page_stack_, 1);
  screens_->addWidget(new QWidget(screens_));  // the log-in screen's place until setLoginScreen()
  screens_->addWidget(workspace_);
  layout->addWidget(screens_, 1);
  setCentralWidget(central);

  connect(navigation_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row < 0) return;
    auto* item = navigation_->item(row);
    const int index = item->data(Qt::UserRole).toInt();
    // Unsaved edits on the page shown: it asks inline and the navigation stays where it was; the
    // page switches once the edits are saved or discarded.
    if (auto* shown = qobject_cast<StationPage*>(page_stack_->currentWidget());
        shown != nullptr && shown != pages_[static_cast<std::size_t>(index)] &&
        !shown->requestLeave([this, index] { showPage(index); })) {
      const QSignalBlocker block(navigation_);
      for (int r = 0; r < navigation_->count(); ++r)
        if (pages_[static_cast<std::size_t>(navigation_->item(r)->data(Qt::UserRole).toInt())] == shown)
          navigation_->setCurrentRow(r);
      return;
    }
    page_stack_->setCurrentWidget(pages_[static_cast<std::size_t>(index)]);
    pages_[static_cast<std::size_t>(index)]->activated();
  });
  connect(log_off_, &QPushButton::clicked, this, [this] { logOffAsked(); });
  connect(estop_, &QPushButton::clicked, this, [this] { (void)station_.emergencyStop(); });
  // Application-wide: works whatever widget has the focus, on every screen.
  auto* shortcut = new QShortcut(QKeySequence(Qt::Key_F12), this);
  shortcut->setContext(Qt::ApplicationShortcut);
  connect(shortcut, &QShortcut::activated, this, [this] { (void)station_.emergencyStop(); });
  connect(&station_, &Station::activeSessionChanged, this, [this](bool running) {
    estop_->setVisible(running);
    log_off_->setEnabled(!running);
  });
  connect(&station_, &Station::actorChanged, this, [this] { refreshAccess(); });

  resize(1280, 800);
  setMinimumSize(1024, 700);
  retranslate();
  refreshAccess();
}

void MainWindow::logOffAsked() {
  // A page with unsaved edits is shown and asks first; the log-off follows a save or a discard.
  const auto again = [this] { logOffAsked(); };
  if (StationPage* shown = currentPage(); shown != nullptr && !shown->requestLeave(again)) return;
  for (StationPage* p : pages_) {
    if (!p->hasUnsavedChanges()) continue;
    if (!showPage(p) || currentPage() != p || !p->requestLeave(again)) return;
  }
  (void)station_.logOff(LogOffReason::Therapist);
}

void MainWindow::setLoginScreen(QWidget* screen) {
  QWidget* old = screens_->widget(0);
  screens_->insertWidget(0, screen);
  screens_->removeWidget(old);
  old->deleteLater();
  login_screen_ = screen;
  refreshAccess();
}

void MainWindow::addPage(StationPage* page) {
  page->setParent(page_stack_);
  pages_.push_back(page);
  page_stack_->addWidget(page);
  page->retranslate();
  connect(page, &StationPage::titleChanged, this, [this] { refreshNavigation(); });
  refreshNavigation();
}

bool MainWindow::showPage(int index) {
  for (int row = 0; row < navigation_->count(); ++row) {
    if (navigation_->item(row)->data(Qt::UserRole).toInt() != index) continue;
    navigation_->setCurrentRow(row);
    return true;
  }
  return false;
}

bool MainWindow::showPage(StationPage* page) {
  for (std::size_t i = 0; i < pages_.size(); ++i)
    if (pages_[i] == page) return showPage(static_cast<int>(i));
  return false;
}

StationPage* MainWindow::currentPage() const {
  return screens_->currentWidget() == workspace_ ? qobject_cast<StationPage*>(page_stack_->currentWidget()) : nullptr;
}

void MainWindow::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QMainWindow::changeEvent(e);
}

void MainWindow::retranslate() {
  setWindowTitle(tr("ULEL therapy station"));
  product_->setText(tr("ULEL therapy station"));
  log_off_->setText(tr("Log off"));
  estop_->setText(tr("EMERGENCY STOP (F12)"));
  estop_->setToolTip(tr("Zero torque and brakes at once, then the session stops. Shortcut: F12."));
  estop_->setAccessibleName(tr("Emergency stop"));
  refreshAccess();
}

void MainWindow::refreshAccess() {
  const auto& actor = station_.actor();
  if (actor) {
    const auto& account = actor->account();
    therapist_->setText(
        account ? tr("Logged in: %1 (%2)")
                      .arg(QString::fromStdString(account->display_name), QString::fromStdString(account->username))
                : tr("Setup mode: no account yet"));
  } else {
    therapist_->setText(tr("Nobody logged in"));
  }
  log_off_->setVisible(actor.has_value());
  screens_->setCurrentIndex(actor ? 1 : 0);
  refreshNavigation();
}

void MainWindow::refreshNavigation() {
  const auto& actor = station_.actor();
  const bool admin = actor && actor->account() && actor->account()->role == database::Role::Admin;
  StationPage* current = qobject_cast<StationPage*>(page_stack_->currentWidget());
  const QSignalBlocker block(navigation_);
  navigation_->clear();
  int current_row = -1;
  for (std::size_t i = 0; i < pages_.size(); ++i) {
    if (pages_[i]->adminOnly() && !admin) continue;
    auto* item = new QListWidgetItem(pages_[i]->title(), navigation_);
    item->setData(Qt::UserRole, static_cast<int>(i));
    if (pages_[i] == current) current_row = navigation_->count() - 1;
  }
  if (current_row < 0 && navigation_->count() > 0) {
    current_row = 0;
    const int index = navigation_->item(0)->data(Qt::UserRole).toInt();
    page_stack_->setCurrentWidget(pages_[static_cast<std::size_t>(index)]);
  }
  navigation_->setCurrentRow(current_row);
  // As wide as the longest title of any page (also those hidden from this actor: the width does not
  // jump at an admin's log-in), so the pages keep the room at 1280 px.
  int widest = 0;
  for (const StationPage* page : pages_)
    widest = std::max(widest, navigation_->fontMetrics().horizontalAdvance(page->title()));
  navigation_->setFixedWidth(std::clamp(widest + 40, 150, 260));
}

}  // namespace ulel::app
