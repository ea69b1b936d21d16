// The patient editor's form: its fields, their labels and error lines, the clinical and range rows, and
// the buttons (PatientEditor::buildForm); patient_editor.cpp fills, reads, saves and archives.
#include <QComboBox>
#include <QFont>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStyle>
#include <QVBoxLayout>

#include "gui/patients/field_message.hpp"
#include "gui/patients/patient_editor.hpp"
#include "text/joint_text.hpp"

namespace ulel::app {
namespace {
constexpr int kButtonHeight_px = 40;
}  // namespace

void PatientEditor::buildForm() {
  auto* outer = new QVBoxLayout(this);
  hint_ = new QLabel(this);
  hint_->setObjectName(QStringLiteral("patientEditorHint"));
  hint_->setWordWrap(true);
  hint_->setAlignment(Qt::AlignCenter);
  outer->addWidget(hint_);

  form_ = new QWidget(this);
  auto* v = new QVBoxLayout(form_);
  v->setContentsMargins(0, 0, 0, 0);
  heading_ = new QLabel(form_);
  heading_->setObjectName(QStringLiteral("patientEditorHeading"));
  QFont f = heading_->font();
  f.setBold(true);
  f.setPointSizeF(f.pointSizeF() * 1.2);
  heading_->setFont(f);
  heading_->setTextFormat(Qt::PlainText);
  v->addWidget(heading_);
  archived_note_ = new QLabel(form_);
  archived_note_->setObjectName(QStringLiteral("archivedNote"));
  archived_note_->setWordWrap(true);
  v->addWidget(archived_note_);

  auto* grid = new QGridLayout();
  grid->setColumnStretch(1, 1);
  grid->setVerticalSpacing(4);
  v->addLayout(grid);
  int row = 0;
  // One row: its label, the field, and the field's message under it.
  const auto addRow = [&](QLabel*& label, QWidget* field, std::optional<PatientField> which,
                          const QString& error_name) {
    label = new QLabel(form_);
    label->setBuddy(field);
    // Level with the field's text; the field's message, if any, goes under the field.
    label->setMinimumHeight(std::min(field->sizeHint().height(), identifier_->sizeHint().height()));
    label->setAlignment(Qt::AlignLeft | Qt::AlignVCenter);
    auto* cell = new QWidget(form_);
    auto* cv = new QVBoxLayout(cell);
    cv->setContentsMargins(0, 0, 0, 0);
    cv->setSpacing(0);
    cv->addWidget(field);
    if (which) {
      auto* message = new FieldMessage(error_name, cell);
      cv->addWidget(message);
      messages_[*which] = message;
    }
    grid->addWidget(label, row, 0, Qt::AlignLeft | Qt::AlignTop);
    grid->addWidget(cell, row, 1);
    ++row;
  };
  const auto lineEdit = [&](const char* name) {
    auto* e = new QLineEdit(form_);
    e->setObjectName(QString::fromLatin1(name));
    return e;
  };
  // A text field's row; `edit` is set before the row is made (addRow measures identifier_).
  const auto lineRow = [&](QLineEdit*& edit, QLabel*& label, const char* name, PatientField which,
                           const QString& error_name) { addRow(label, edit = lineEdit(name), which, error_name); };
  lineRow(identifier_, identifier_label_, "identifierEdit", PatientField::Identifier,
          QStringLiteral("identifierError"));
  lineRow(name_, name_label_, "nameEdit", PatientField::Name, QStringLiteral("nameError"));
  lineRow(birth_date_, birth_date_label_, "birthDateEdit", PatientField::BirthDate, QStringLiteral("birthDateError"));
  sex_ = new QComboBox(form_);
  sex_->setObjectName(QStringLiteral("sexCombo"));
  for (const auto s : {database::Sex::Unspecified, database::Sex::Female, database::Sex::Male, database::Sex::Other})
    sex_->addItem(QString(), static_cast<int>(s));
  addRow(sex_label_, sex_, std::nullopt, {});
  lineRow(height_, height_label_, "heightEdit", PatientField::Height, QStringLiteral("heightError"));
  lineRow(mass_, mass_label_, "massEdit", PatientField::Mass, QStringLiteral("massError"));
  side_ = new QComboBox(form_);
  side_->setObjectName(QStringLiteral("sideCombo"));
  for (const auto s : {database::AffectedSide::None, database::AffectedSide::Left, database::AffectedSide::Right,
                       database::AffectedSide::Both})
    side_->addItem(QString(), static_cast<int>(s));
  addRow(side_label_, side_, std::nullopt, {});

  ranges_heading_ = new QLabel(form_);
  ranges_heading_->setWordWrap(true);
  QFont bold = ranges_heading_->font();
  bold.setBold(true);
  ranges_heading_->setFont(bold);
  grid->addWidget(ranges_heading_, row++, 0, 1, 2);
  for (int j = 0; j < kJoints; ++j) {
    RangeRow& r = ranges_[static_cast<std::size_t>(j)];
    auto* pair = new QWidget(form_);
    auto* h = new QHBoxLayout(pair);
    h->setContentsMargins(0, 0, 0, 0);
    r.min_deg = lineEdit(QStringLiteral("rangeMinEdit_%1").arg(jointKey(j)).toLatin1().constData());
    r.max_deg = lineEdit(QStringLiteral("rangeMaxEdit_%1").arg(jointKey(j)).toLatin1().constData());
    r.to = new QLabel(pair);
    h->addWidget(r.min_deg, 1);
    h->addWidget(r.to);
    h->addWidget(r.max_deg, 1);
    addRow(r.label, pair, rangeField(j), QStringLiteral("rangeError_%1").arg(jointKey(j)));
  }

  auto* spasm_cell = new QWidget(form_);
  auto* sv = new QVBoxLayout(spasm_cell);
  sv->setContentsMargins(0, 0, 0, 0);
  spasm_ = new QComboBox(spasm_cell);
  spasm_->setObjectName(QStringLiteral("spasmCombo"));
  for (const auto s :
       {session::SpasmSensitivity::Low, session::SpasmSensitivity::Medium, session::SpasmSensitivity::High})
    spasm_->addItem(QString(), static_cast<int>(s));
  spasm_hint_ = new QLabel(spasm_cell);
  spasm_hint_->setObjectName(QStringLiteral("spasmHint"));
  spasm_hint_->setWordWrap(true);
  sv->addWidget(spasm_);
  sv->addWidget(spasm_hint_);
  addRow(spasm_label_, spasm_cell, std::nullopt, {});
  spasm_label_->setBuddy(spasm_);
  connect(spasm_, &QComboBox::currentIndexChanged, this, [this] { updateSpasmHint(); });

  notes_ = new QPlainTextEdit(form_);
  notes_->setObjectName(QStringLiteral("notesEdit"));
  notes_->setTabChangesFocus(true);
  notes_->setMinimumHeight(80);
  notes_->setMaximumHeight(140);
  addRow(notes_label_, notes_, std::nullopt, {});

  form_message_ = new FieldMessage(QStringLiteral("formError"), form_);
  v->addWidget(form_message_);

  auto* buttons = new QHBoxLayout();
  const auto button = [&](const char* name, QStyle::StandardPixmap icon) {
    auto* b = new QPushButton(form_);
    b->setObjectName(QString::fromLatin1(name));
    b->setIcon(style()->standardIcon(icon));
    b->setMinimumHeight(kButtonHeight_px);
    buttons->addWidget(b);
    return b;
  };
  save_ = button("patientSaveButton", QStyle::SP_DialogSaveButton);
  save_->setDefault(true);
  discard_ = button("discardButton", QStyle::SP_DialogResetButton);
  buttons->addStretch(1);
  archive_ = button("archiveButton", QStyle::SP_TrashIcon);
  restore_ = button("restoreButton", QStyle::SP_BrowserReload);
  v->addLayout(buttons);
  status_ = new QLabel(form_);
  status_->setObjectName(QStringLiteral("patientStatus"));
  status_->setWordWrap(true);
  status_->setTextFormat(Qt::PlainText);
  v->addWidget(status_);
  v->addStretch(1);
  outer->addWidget(form_, 1);

  connect(save_, &QPushButton::clicked, this, [this] { (void)save(); });
  connect(discard_, &QPushButton::clicked, this, [this] { discard(); });
  connect(archive_, &QPushButton::clicked, this, [this] { setArchived(true); });
  connect(restore_, &QPushButton::clicked, this, [this] { setArchived(false); });
  for (QLineEdit* e : {identifier_, name_, birth_date_, height_, mass_})
    connect(e, &QLineEdit::returnPressed, this, [this] { (void)save(); });
}

}  // namespace ulel::app
