#include "gui/shell/login_screen.hpp"

#include <QCheckBox>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QStyle>
#include <QVBoxLayout>
#include <memory>
#include <optional>

#include "gui/shell/demo_clinic.hpp"
#include "gui/shell/shell_text.hpp"
#include "gui/shell/station_worker.hpp"
#include "gui/station.hpp"

namespace ulel::app {

namespace {
constexpr int kTouchTarget_px = 48;

QLineEdit* lineEdit(QWidget* parent, const char* name, bool secret) {
  auto* e = new QLineEdit(parent);
  e->setObjectName(QString::fromLatin1(name));
  e->setMinimumHeight(36);
  if (secret) e->setEchoMode(QLineEdit::Password);
  return e;
}

QLabel* title(QWidget* parent) {
  auto* l = new QLabel(parent);
  QFont f = l->font();
  f.setBold(true);
  f.setPointSizeF(f.pointSizeF() * 1.4);
  l->setFont(f);
  return l;
}
}  // namespace

LoginScreen::LoginScreen(Station& station, QWidget* parent) : QWidget(parent), station_(station) {
  setObjectName(QStringLiteral("loginScreen"));
  worker_ = new StationWorker(station_.databasePath(), PasswordCost::Interactive, this);

  auto* card = new QWidget(this);
  card->setMaximumWidth(560);
  auto* card_layout = new QVBoxLayout(card);
  forms_ = new QWidget(card);
  auto* forms_layout = new QVBoxLayout(forms_);
  forms_layout->setContentsMargins(0, 0, 0, 0);

  // The log-in form.
  auto* login_form = login_form_ = new QWidget(forms_);
  auto* lf = new QVBoxLayout(login_form);
  login_title_ = title(login_form);
  auto* lf_fields = new QFormLayout();
  user_label_ = new QLabel(login_form);
  password_label_ = new QLabel(login_form);
  user_ = lineEdit(login_form, "loginUser", false);
  password_ = lineEdit(login_form, "loginPassword", true);
  lf_fields->addRow(user_label_, user_);
  lf_fields->addRow(password_label_, password_);
  login_ = new QPushButton(login_form);
  login_->setObjectName(QStringLiteral("loginButton"));
  login_->setMinimumHeight(kTouchTarget_px);
  login_->setDefault(true);
  lf->addWidget(login_title_);
  lf->addLayout(lf_fields);
  lf->addWidget(login_);
  forms_layout->addWidget(login_form);

  // The first-admin form.
  auto* setup_form = setup_form_ = new QWidget(forms_);
  auto* sf = new QVBoxLayout(setup_form);
  setup_title_ = title(setup_form);
  setup_text_ = new QLabel(setup_form);
  setup_text_->setWordWrap(true);
  auto* sf_fields = new QFormLayout();
  admin_user_label_ = new QLabel(setup_form);
  admin_name_label_ = new QLabel(setup_form);
  admin_password_label_ = new QLabel(setup_form);
  admin_repeat_label_ = new QLabel(setup_form);
  admin_user_ = lineEdit(setup_form, "firstAdminUser", false);
  admin_name_ = lineEdit(setup_form, "firstAdminName", false);
  admin_password_ = lineEdit(setup_form, "firstAdminPassword", true);
  admin_repeat_ = lineEdit(setup_form, "firstAdminRepeat", true);
  sf_fields->addRow(admin_user_label_, admin_user_);
  sf_fields->addRow(admin_name_label_, admin_name_);
  sf_fields->addRow(admin_password_label_, admin_password_);
  sf_fields->addRow(admin_repeat_label_, admin_repeat_);
  demo_clinic_ = new QCheckBox(setup_form);
  demo_clinic_->setObjectName(QStringLiteral("firstAdminDemoClinic"));
  demo_clinic_->setMinimumHeight(36);
  create_admin_ = new QPushButton(setup_form);
  create_admin_->setObjectName(QStringLiteral("firstAdminButton"));
  create_admin_->setMinimumHeight(kTouchTarget_px);
  sf->addWidget(setup_title_);
  sf->addWidget(setup_text_);
  sf->addLayout(sf_fields);
  sf->addWidget(demo_clinic_);
  sf->addWidget(create_admin_);
  forms_layout->addWidget(setup_form);
  card_layout->addWidget(forms_);

  // Inline message (icon and text: colour never alone) and the busy indicator.
  auto* message_row = new QHBoxLayout();
  message_icon_ = new QLabel(card);
  message_icon_->setPixmap(style()->standardIcon(QStyle::SP_MessageBoxWarning).pixmap(24, 24));
  message_icon_->setVisible(false);
  message_ = new QLabel(card);
  message_->setObjectName(QStringLiteral("loginMessage"));
  message_->setWordWrap(true);
  message_->setStyleSheet(QStringLiteral("color: #b71c1c;"));
  message_row->addWidget(message_icon_, 0, Qt::AlignTop);
  message_row->addWidget(message_, 1);
  card_layout->addLayout(message_row);
  busy_bar_ = new QProgressBar(card);
  busy_bar_->setObjectName(QStringLiteral("loginBusy"));
  busy_bar_->setRange(0, 0);  // indeterminate: Argon2 gives no progress
  busy_bar_->setTextVisible(false);
  busy_bar_->setVisible(false);
  busy_text_ = new QLabel(card);
  busy_text_->setVisible(false);
  card_layout->addWidget(busy_bar_);
  card_layout->addWidget(busy_text_);

  auto* outer = new QVBoxLayout(this);
  outer->addStretch(1);
  auto* row = new QHBoxLayout();
  row->addStretch(1);
  row->addWidget(card, 2);
  row->addStretch(1);
  outer->addLayout(row);
  outer->addStretch(2);

  connect(login_, &QPushButton::clicked, this, &LoginScreen::logIn);
  connect(password_, &QLineEdit::returnPressed, this, &LoginScreen::logIn);
  connect(user_, &QLineEdit::returnPressed, password_, qOverload<>(&QWidget::setFocus));
  connect(create_admin_, &QPushButton::clicked, this, &LoginScreen::createFirstAdmin);
  connect(admin_repeat_, &QLineEdit::returnPressed, this, &LoginScreen::createFirstAdmin);
  connect(worker_, &StationWorker::busyChanged, this, &LoginScreen::setBusy);
  connect(&station_, &Station::actorChanged, this, [this] {
    if (!station_.actor()) refresh();  // logged off (by hand or after inactivity): a clean form
  });

  retranslate();
  refresh();
}

bool LoginScreen::showsFirstAdminForm() const { return !setup_form_->isHidden(); }
bool LoginScreen::busy() const { return worker_->busy(); }

void LoginScreen::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(e);
}

void LoginScreen::showEvent(QShowEvent* e) {
  if (!worker_->busy()) refresh();  // another process may have created the first admin meanwhile
  QWidget::showEvent(e);
}

void LoginScreen::retranslate() {
  login_title_->setText(tr("Log in"));
  user_label_->setText(tr("User name"));
  password_label_->setText(tr("Password"));
  login_->setText(tr("Log in"));
  setup_title_->setText(tr("Welcome: create the first administrator"));
  setup_text_->setText(
      tr("This database has no account yet. The first account is an administrator: it creates the "
         "therapists' accounts and sees the audit trail. The password needs at least 10 characters and must "
         "not be the user name."));
  admin_user_label_->setText(tr("User name (a-z 0-9 . _ -)"));
  admin_name_label_->setText(tr("Full name"));
  admin_password_label_->setText(tr("Password"));
  admin_repeat_label_->setText(tr("Password again"));
  demo_clinic_->setText(tr("Also add the demo clinic (sample patients, example protocols, simulated sessions)"));
  demo_clinic_->setToolTip(tr("For a first look at the station; not for a clinic's real database."));
  create_admin_->setText(tr("Create the administrator and log in"));
}

void LoginScreen::refresh() {
  const bool first_admin = !station_.services().accounts().loginRequired();
  setup_form_->setVisible(first_admin);
  login_form_->setVisible(!first_admin);
  password_->clear();
  admin_password_->clear();
  admin_repeat_->clear();
  showError(QString());
}

void LoginScreen::showError(const QString& text) {
  message_->setText(text);
  message_->setVisible(!text.isEmpty());
  message_icon_->setVisible(!text.isEmpty());
}

void LoginScreen::setBusy(bool busy) {
  busy_bar_->setVisible(busy);
  busy_text_->setVisible(busy);
  forms_->setEnabled(!busy);
}

void LoginScreen::logIn() {
  if (worker_->busy()) return;
  showError(QString());
  auto actor = std::make_shared<std::optional<Actor>>();
  const std::string user = user_->text().trimmed().toStdString();
  const std::string password = password_->text().toStdString();
  password_->clear();
  busy_text_->setText(tr("Checking the password…"));
  worker_->run(
      [actor, user, password](StationServices& services) { *actor = services.accounts().login(user, password); },
      [this, actor](std::exception_ptr error) {
        if (error || !*actor) {
          showError(error ? ShellText::errorMessage(error) : ShellText::loginFailed());
          password_->setFocus();
          return;
        }
        station_.logIn(**actor);
      });
}

void LoginScreen::createFirstAdmin() {
  if (worker_->busy()) return;
  showError(QString());
  if (admin_password_->text() != admin_repeat_->text()) {
    showError(ShellText::passwordsDiffer());
    admin_password_->clear();
    admin_repeat_->clear();
    admin_password_->setFocus();
    return;
  }
  const QString user = admin_user_->text().trimmed();
  NewAccount account{user.toStdString(),
                     (admin_name_->text().trimmed().isEmpty() ? user : admin_name_->text().trimmed()).toStdString(),
                     admin_password_->text().toStdString(), Role::Admin};
  admin_password_->clear();
  admin_repeat_->clear();
  const bool demo = demo_clinic_->isChecked();
  busy_text_->setText(demo ? tr("Creating the administrator and the demo clinic…") : tr("Checking the password…"));
  auto actor = std::make_shared<std::optional<Actor>>();
  worker_->run(
      [actor, account, demo](StationServices& services) {
        // refused once any login account exists
        (void)services.accounts().add(Actor::setupMode(), account);
        *actor = services.accounts().login(account.username, account.password);
        if (demo) (void)seedDemoClinic(services, **actor);  // on the worker's connection, as the new admin
      },
      [this, actor](std::exception_ptr error) {
        // The admin exists and logs in even if the demo clinic stopped part-way (what it stored stays).
        if (*actor) {
          station_.logIn(**actor);
          return;
        }
        if (error) {
          showError(ShellText::errorMessage(error));
          if (station_.services().accounts().loginRequired()) {  // someone else was first: log in instead
            setup_form_->setVisible(false);
            login_form_->setVisible(true);
          }
        }
      });
}

}  // namespace ulel::app
