#pragma once
// The screen shown while nobody is logged in. On a database without a login account it offers
// to create the first administrator (AccessControl::addAccount in setup mode, then logs in as
// that admin); otherwise it asks for the user name and password (AccessControl::login, then
// Station::logIn). The Argon2 hashing runs on a StationWorker, off the GUI thread, with a busy
// indicator; a refusal is shown inline under the form (never a dialog), in the CLI's words.
// The first-admin form can also add the demo clinic (demo_clinic.hpp) as that admin, for a
// first look at the station; it is off by default (a clinic's database holds real patients).
#include <QWidget>

class QCheckBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;

namespace ulel::app {

class Station;
class StationWorker;

class LoginScreen : public QWidget {
  Q_OBJECT
 public:
  explicit LoginScreen(Station& station, QWidget* parent = nullptr);

  /// True while the first-admin form is shown (the database has no login account).
  [[nodiscard]] bool showsFirstAdminForm() const;
  /// A log-in or account creation is being checked (the busy indicator shows).
  [[nodiscard]] bool busy() const;

 protected:
  void changeEvent(QEvent* e) override;
  void showEvent(QShowEvent* e) override;

 private:
  void retranslate();
  /// Picks the form (first admin or log-in) and clears passwords and messages.
  void refresh();
  void logIn();
  void createFirstAdmin();
  void showError(const QString& text);
  void setBusy(bool busy);

  Station& station_;
  StationWorker* worker_ = nullptr;
  QWidget* forms_ = nullptr;  // holds the two forms; only one is shown
  QWidget* login_form_ = nullptr;
  QWidget* setup_form_ = nullptr;
  QLabel* login_title_ = nullptr;
  QLabel* user_label_ = nullptr;
  QLabel* password_label_ = nullptr;
  QLineEdit* user_ = nullptr;
  QLineEdit* password_ = nullptr;
  QPushButton* login_ = nullptr;
  QLabel* setup_title_ = nullptr;
  QLabel* setup_text_ = nullptr;
  QLabel* admin_user_label_ = nullptr;
  QLabel* admin_name_label_ = nullptr;
  QLabel* admin_password_label_ = nullptr;
  QLabel* admin_repeat_label_ = nullptr;
  QLineEdit* admin_user_ = nullptr;
  QLineEdit* admin_name_ = nullptr;
  QLineEdit* admin_password_ = nullptr;
  QLineEdit* admin_repeat_ = nullptr;
  QCheckBox* demo_clinic_ = nullptr;
  QPushButton* create_admin_ = nullptr;
  QLabel* message_icon_ = nullptr;
  QLabel* message_ = nullptr;
  QProgressBar* busy_bar_ = nullptr;
  QLabel* busy_text_ = nullptr;
};

}  // namespace ulel::app
