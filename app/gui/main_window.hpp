#pragma once
// The station's main window. Top: the header bar, always visible: the product name, the
// logged-in therapist, log off, and while a session runs the emergency stop (also the F12 key
// and Ctrl+Space, application-wide shortcuts that work on every screen). Below it either the
// log-in screen (nobody logged in) or the workspace: the navigation list and the current page.
// The GUI never opens a modal dialog while a session runs, so nothing covers the e-stop.
#include <QMainWindow>
#include <QPointer>
#include <vector>

class QLabel;
class QListWidget;
class QPushButton;
class QStackedWidget;

namespace ulel::app {

class Station;
class StationPage;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(Station& station, QWidget* parent = nullptr);

  /// The screen shown while nobody is logged in (log-in, first-admin setup).
  void setLoginScreen(QWidget* screen);
  /// Adds a page to the navigation (the window takes ownership).
  void addPage(StationPage* page);
  /// Shows the page (by its position in addPage order); false if it does not exist or is hidden.
  bool showPage(int index);
  bool showPage(StationPage* page);
  [[nodiscard]] const std::vector<StationPage*>& pages() const noexcept { return pages_; }
  [[nodiscard]] StationPage* currentPage() const;
  [[nodiscard]] QPushButton* emergencyStopButton() const noexcept { return estop_; }

 protected:
  void changeEvent(QEvent* e) override;

 private:
  /// The log-off button: pages with unsaved edits ask first (inline), then the station logs off.
  void logOffAsked();
  void retranslate();
  void refreshAccess();
  void refreshNavigation();

  Station& station_;
  QLabel* product_ = nullptr;
  QLabel* therapist_ = nullptr;
  QPushButton* log_off_ = nullptr;
  QPushButton* estop_ = nullptr;
  QStackedWidget* screens_ = nullptr;  // [login screen, workspace]
  QWidget* workspace_ = nullptr;
  QPointer<QWidget> login_screen_;
  QListWidget* navigation_ = nullptr;
  QStackedWidget* page_stack_ = nullptr;
  std::vector<StationPage*> pages_;
};

}  // namespace ulel::app
