#pragma once
// Accounts (admins only): the list, a new account, disable / enable, and a password reset. Every
// change goes through AccessControl, so the role rules apply (an admin cannot disable their own
// account, the password rule, unique user names) and the audit rows are written. Creating an
// account and resetting a password hash with Argon2 on a StationWorker, off the GUI thread.
// Refusals show inline, in the CLI's words. No dialog: the page may be open while a session runs.
#include "gui/station_page.hpp"

class QComboBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableView;

namespace ulel::app {

class AccountsModel;
class StationWorker;

class AccountsPage : public StationPage {
  Q_OBJECT
 public:
  explicit AccountsPage(Station& station, QWidget* parent = nullptr);
  [[nodiscard]] QString title() const override;
  [[nodiscard]] bool adminOnly() const override { return true; }
  void retranslate() override;
  void activated() override { refresh(); }
  [[nodiscard]] AccountsModel* model() const noexcept { return model_; }
  [[nodiscard]] bool busy() const;

 private:
  void refresh();
  void createAccount();
  void setSelectedActive(bool active);
  void resetPassword();
  [[nodiscard]] QString selectedUser() const;
  void showMessage(const QString& text, bool error);

  AccountsModel* model_ = nullptr;
  StationWorker* worker_ = nullptr;
  QLabel* heading_ = nullptr;
  QTableView* table_ = nullptr;
  QPushButton* disable_ = nullptr;
  QPushButton* enable_ = nullptr;
  QGroupBox* add_box_ = nullptr;
  QLabel* user_label_ = nullptr;
  QLabel* name_label_ = nullptr;
  QLabel* role_label_ = nullptr;
  QLabel* password_label_ = nullptr;
  QLabel* repeat_label_ = nullptr;
  QLineEdit* user_ = nullptr;
  QLineEdit* name_ = nullptr;
  QComboBox* role_ = nullptr;
  QLineEdit* password_ = nullptr;
  QLineEdit* repeat_ = nullptr;
  QPushButton* create_ = nullptr;
  QGroupBox* reset_box_ = nullptr;
  QLabel* new_password_label_ = nullptr;
  QLabel* new_repeat_label_ = nullptr;
  QLineEdit* new_password_ = nullptr;
  QLineEdit* new_repeat_ = nullptr;
  QPushButton* reset_ = nullptr;
  QLabel* message_icon_ = nullptr;
  QLabel* message_ = nullptr;
  QProgressBar* busy_bar_ = nullptr;
};

}  // namespace ulel::app
