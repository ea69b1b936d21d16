#pragma once
// The inline patient form (no dialog): every field of the record (PatientData):
// identifier, name, birth date, sex, height, mass, affected side, the prescribed range per joint
// in degrees (rad inside), the spasm sensitivity and the notes. Save creates or edits the
// patient through PatientService with the logged-in actor (audit rows; the service checks
// ManagePatients first). The repository validates: its error appears under the
// field it names, in the words the CLI prints (errorText of the same coded error); nothing is
// written then. Archive and restore replace deletion.
//
// An edit applies only the fields the therapist changed to the record as stored at the time of
// the save (PatientService::modify), so it never undoes another station's edit of others.
// A number the therapist did not touch keeps its stored value exactly (no degree round trip).
#include <QString>
#include <QWidget>
#include <array>
#include <cstdint>
#include <map>
#include <optional>

#include "gui/patients/patient_field.hpp"
#include "patients/patient_service.hpp"
#include "ulel/types.hpp"

class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;

namespace ulel::app {

class FieldMessage;
class Station;

class PatientEditor : public QWidget {
  Q_OBJECT
 public:
  explicit PatientEditor(Station& station, QWidget* parent = nullptr);

  /// Nothing chosen: the form is hidden behind a hint.
  void showNone();
  /// An empty form for a new patient (the record's defaults).
  void startNew();
  /// Loads patient `id` from the database (a NotFoundError shows as the form's message).
  void showPatient(std::int64_t id);

  /// The patient shown (nullopt: none, or a new one not saved yet).
  [[nodiscard]] std::optional<std::int64_t> patientId() const noexcept { return id_; }
  [[nodiscard]] bool isNew() const noexcept { return mode_ == Mode::New; }
  /// The form differs from what was loaded.
  [[nodiscard]] bool hasUnsavedChanges() const;

  /// Saves the form (create or edit). False, with the messages shown, if anything was refused.
  bool save();
  /// Drops the edits: a patient shows as stored, a new one's form closes.
  void discardChanges() { discard(); }
  /// The patient's identifier as loaded (a new one: as typed), for messages and the audit trail.
  [[nodiscard]] QString shownIdentifier() const;
  void retranslate();

 Q_SIGNALS:
  /// A patient was created or edited (or archived, restored): lists re-read the database.
  void patientChanged(std::int64_t id);
  /// The new-patient form was discarded.
  void newDiscarded();

 private:
  enum class Mode { None, New, Edit };
  struct RangeRow {
    QLabel* label = nullptr;
    QLineEdit* min_deg = nullptr;
    QLineEdit* max_deg = nullptr;
    QLabel* to = nullptr;
  };

  void buildForm();
  void fill(const PatientData& d);
  /// The record the form describes, or nullopt if a value is not even a number (shown inline).
  [[nodiscard]] std::optional<PatientData> readForm();
  void clearMessages();
  void showError(const CodedError& error);
  void setArchiveButtons();
  void discard();
  void setArchived(bool archive);
  void updateSpasmHint();
  [[nodiscard]] QString formSnapshot() const;

  Station& station_;
  Mode mode_ = Mode::None;
  std::optional<std::int64_t> id_;
  PatientData loaded_;
  std::optional<std::string> archived_at_;
  QString loaded_snapshot_;
  std::map<QLineEdit*, QString> loaded_text_;  // numbers as filled in: untouched ones keep their value

  QWidget* form_ = nullptr;
  QLabel* hint_ = nullptr;
  QLabel* heading_ = nullptr;
  QLabel* archived_note_ = nullptr;
  QLabel* identifier_label_ = nullptr;
  QLineEdit* identifier_ = nullptr;
  QLabel* name_label_ = nullptr;
  QLineEdit* name_ = nullptr;
  QLabel* birth_date_label_ = nullptr;
  QLineEdit* birth_date_ = nullptr;
  QLabel* sex_label_ = nullptr;
  QComboBox* sex_ = nullptr;
  QLabel* height_label_ = nullptr;
  QLineEdit* height_ = nullptr;
  QLabel* mass_label_ = nullptr;
  QLineEdit* mass_ = nullptr;
  QLabel* side_label_ = nullptr;
  QComboBox* side_ = nullptr;
  QLabel* ranges_heading_ = nullptr;
  std::array<RangeRow, kJoints> ranges_{};
  QLabel* spasm_label_ = nullptr;
  QComboBox* spasm_ = nullptr;
  QLabel* spasm_hint_ = nullptr;
  QLabel* notes_label_ = nullptr;
  QPlainTextEdit* notes_ = nullptr;
  std::map<PatientField, FieldMessage*> messages_;
  FieldMessage* form_message_ = nullptr;
  QLabel* status_ = nullptr;
  QPushButton* save_ = nullptr;
  QPushButton* discard_ = nullptr;
  QPushButton* archive_ = nullptr;
  QPushButton* restore_ = nullptr;
};

}  // namespace ulel::app
