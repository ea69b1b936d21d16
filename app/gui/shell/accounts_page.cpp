#include "gui/shell/accounts_page.hpp"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QStyle>
#include <QTableView>
#include <QVBoxLayout>

#include "gui/page_widgets.hpp"
#include "gui/shell/accounts_model.hpp"
#include "gui/shell/shell_text.hpp"
#include "gui/shell/station_worker.hpp"
#include "gui/station.hpp"

namespace ulel::app {

namespace {
constexpr int kButtonHeight_px = 40;

QLineEdit* field(QWidget* parent, const char* name, bool secret) {
  auto* e = new QLineEdit(parent);
  e->setObjectName(QString::fromLatin1(name));
  if (secret) e->setEchoMode(QLineEdit::Password);
  return e;
}
QPushButton* button(QWidget* parent, const char* name) {
  auto* b = new QPushButton(parent);
  b->setObjectName(QString::fromLatin1(name));
  b->setMinimumHeight(kButtonHeight_px);
  return b;
}
}  // namespace

AccountsPage::AccountsPage(Station& station, QWidget* parent) : StationPage(station, parent) {
  setObjectName(QStringLiteral("accounts"));
  model_ = new AccountsModel(this);
  worker_ = new StationWorker(station.databasePath(), PasswordCost::Interactive, this);
  auto* layout = new QVBoxLayout(this);
  heading_ = makePageHeading(this);
  table_ = makeRecordTable(this, QStringLiteral("accountsTable"), model_);
  auto* row_buttons = new QHBoxLayout();
  disable_ = button(this, "disableAccountButton");
  enable_ = button(this, "enableAccountButton");
  row_buttons->addWidget(disable_);
  row_buttons->addWidget(enable_);
  row_buttons->addStretch(1);

  add_box_ = new QGroupBox(this);
  auto* add_form = new QFormLayout(add_box_);
  user_label_ = new QLabel(add_box_);
  name_label_ = new QLabel(add_box_);
  role_label_ = new QLabel(add_box_);
  password_label_ = new QLabel(add_box_);
  repeat_label_ = new QLabel(add_box_);
  user_ = field(add_box_, "newAccountUser", false);
  name_ = field(add_box_, "newAccountName", false);
  role_ = new QComboBox(add_box_);
  role_->setObjectName(QStringLiteral("newAccountRole"));
  role_->addItem(QString(), static_cast<int>(Role::Therapist));
  role_->addItem(QString(), static_cast<int>(Role::Admin));
  password_ = field(add_box_, "newAccountPassword", true);
  repeat_ = field(add_box_, "newAccountRepeat", true);
  create_ = button(add_box_, "createAccountButton");
  add_form->addRow(user_label_, user_);
  add_form->addRow(name_label_, name_);
  add_form->addRow(role_label_, role_);
  add_form->addRow(password_label_, password_);
  add_form->addRow(repeat_label_, repeat_);
  add_form->addRow(QString(), create_);

  reset_box_ = new QGroupBox(this);
  auto* reset_form = new QFormLayout(reset_box_);
  new_password_label_ = new QLabel(reset_box_);
  new_repeat_label_ = new QLabel(reset_box_);
  new_password_ = field(reset_box_, "resetPassword", true);
  new_repeat_ = field(reset_box_, "resetRepeat", true);
  reset_ = button(reset_box_, "resetPasswordButton");
  reset_form->addRow(new_password_label_, new_password_);
  reset_form->addRow(new_repeat_label_, new_repeat_);
  reset_form->addRow(QString(), reset_);

  auto* forms = new QHBoxLayout();
  forms->addWidget(add_box_, 1);
  forms->addWidget(reset_box_, 1, Qt::AlignTop);

  auto* message_row = new QHBoxLayout();
  message_icon_ = new QLabel(this);
  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("accountsMessage"));
  message_->setWordWrap(true);
  message_row->addWidget(message_icon_, 0, Qt::AlignTop);
  message_row->addWidget(message_, 1);
  busy_bar_ = new QProgressBar(this);
  busy_bar_->setObjectName(QStringLiteral("accountsBusy"));
  busy_bar_->setRange(0, 0);
  busy_bar_->setTextVisible(false);
  busy_bar_->setVisible(false);

  layout->addWidget(heading_);
  layout->addWidget(table_, 1);
  layout->addLayout(row_buttons);
  layout->addLayout(forms);
  layout->addLayout(message_row);
  layout->addWidget(busy_bar_);
  showMessage(QString(), false);

  connect(create_, &QPushButton::clicked, this, &AccountsPage::createAccount);
  connect(disable_, &QPushButton::clicked, this, [this] { setSelectedActive(false); });
  connect(enable_, &QPushButton::clicked, this, [this] { setSelectedActive(true); });
  connect(reset_, &QPushButton::clicked, this, &AccountsPage::resetPassword);
  connect(worker_, &StationWorker::busyChanged, this, [this](bool busy) {
    busy_bar_->setVisible(busy);
    add_box_->setEnabled(!busy);
    reset_box_->setEnabled(!busy);
  });
  connect(&station, &Station::actorChanged, this, [this] {
    if (!this->station().actor()) model_->setRows({});  // nothing stays on screen after a log-off
  });
}

QString AccountsPage::title() const { return tr("Accounts"); }
bool AccountsPage::busy() const { return worker_->busy(); }

void AccountsPage::retranslate() {
  heading_->setText(tr("Accounts"));
  disable_->setText(tr("Disable the selected account"));
  enable_->setText(tr("Enable the selected account"));
  add_box_->setTitle(tr("New account"));
  user_label_->setText(tr("User name (a-z 0-9 . _ -)"));
  name_label_->setText(tr("Full name"));
  role_label_->setText(tr("Role"));
  role_->setItemText(0, tr("therapist"));
  role_->setItemText(1, tr("administrator"));
  password_label_->setText(tr("Password (at least 10 characters)"));
  repeat_label_->setText(tr("Password again"));
  create_->setText(tr("Create the account"));
  reset_box_->setTitle(tr("New password for the selected account"));
  new_password_label_->setText(tr("New password"));
  new_repeat_label_->setText(tr("Password again"));
  reset_->setText(tr("Set the password"));
  model_->retranslate();
}

void AccountsPage::showMessage(const QString& text, bool error) {
  message_->setText(text);
  message_->setStyleSheet(error ? QStringLiteral("color: #b71c1c;") : QString());
  message_icon_->setPixmap(
      style()->standardIcon(error ? QStyle::SP_MessageBoxWarning : QStyle::SP_DialogApplyButton).pixmap(20, 20));
  message_->setVisible(!text.isEmpty());
  message_icon_->setVisible(!text.isEmpty());
}

void AccountsPage::refresh() {
  const auto& actor = station().actor();
  if (!actor) return;
  const QString selected = selectedUser();
  try {
    model_->setRows(station().services().accounts().list(*actor));
    table_->resizeColumnsToContents();
    const auto& accounts = model_->rows();
    for (std::size_t r = 0; r < accounts.size(); ++r)  // the same account stays selected
      if (QString::fromStdString(accounts[r].username) == selected) table_->selectRow(static_cast<int>(r));
  } catch (...) {
    model_->setRows({});
    showMessage(ShellText::errorMessage(std::current_exception()), true);
  }
}

QString AccountsPage::selectedUser() const {
  const auto rows = table_->selectionModel()->selectedRows();
  const database::Therapist* t = rows.isEmpty() ? nullptr : model_->rowAt(rows.first().row());
  return t != nullptr ? QString::fromStdString(t->username) : QString();
}

void AccountsPage::createAccount() {
  const auto& actor = station().actor();
  if (!actor || worker_->busy()) return;
  if (password_->text() != repeat_->text()) {
    showMessage(ShellText::passwordsDiffer(), true);
    password_->clear();
    repeat_->clear();
    return;
  }
  const QString user = user_->text().trimmed();
  const NewAccount account{user.toStdString(),
                           (name_->text().trimmed().isEmpty() ? user : name_->text().trimmed()).toStdString(),
                           password_->text().toStdString(), static_cast<Role>(role_->currentData().toInt())};
  password_->clear();
  repeat_->clear();
  showMessage(QString(), false);
  const Actor by = *actor;
  worker_->run([by, account](StationServices& services) { (void)services.accounts().add(by, account); },
               [this, user](std::exception_ptr error) {
                 if (error) {
                   showMessage(ShellText::errorMessage(error), true);
                 } else {
                   showMessage(tr("Account %1 created.").arg(user), false);
                   user_->clear();
                   name_->clear();
                 }
                 refresh();
               });
}

void AccountsPage::setSelectedActive(bool active) {
  const auto& actor = station().actor();
  const QString user = selectedUser();
  if (!actor || user.isEmpty()) {
    showMessage(tr("Select an account in the list first."), true);
    return;
  }
  try {
    station().services().accounts().setActive(*actor, user.toStdString(), active);  // no hashing: on this thread
    showMessage(active ? tr("Account %1 enabled.").arg(user) : tr("Account %1 disabled.").arg(user), false);
  } catch (...) {
    showMessage(ShellText::errorMessage(std::current_exception()), true);
  }
  refresh();
}

void AccountsPage::resetPassword() {
  const auto& actor = station().actor();
  const QString user = selectedUser();
  if (!actor || worker_->busy()) return;
  if (user.isEmpty()) {
    showMessage(tr("Select an account in the list first."), true);
    return;
  }
  if (new_password_->text() != new_repeat_->text()) {
    showMessage(ShellText::passwordsDiffer(), true);
    new_password_->clear();
    new_repeat_->clear();
    return;
  }
  const std::string password = new_password_->text().toStdString();
  new_password_->clear();
  new_repeat_->clear();
  showMessage(QString(), false);
  const Actor by = *actor;
  worker_->run([by, user, password](
                   StationServices& services) { services.accounts().setPassword(by, user.toStdString(), password); },
               [this, user](std::exception_ptr error) {
                 showMessage(error ? ShellText::errorMessage(error) : tr("New password set for %1.").arg(user),
                             error != nullptr);
                 refresh();
               });
}

}  // namespace ulel::app
