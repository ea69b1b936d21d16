#pragma once
// The Patients screen: the searchable, sortable list (PatientTableModel behind a
// PatientFilterProxy: id, name, last session, sessions done, RTE trend per joint), "Show
// archived", "New patient", and the inline PatientEditor beside the list. Choosing a patient
// makes it the station's current patient (the protocol, session and review screens follow it);
// the list follows the current patient when another screen changes it.
// Reads need Permission::ViewPatients, writes ManagePatients (AccessControl::require).
// Unsaved edits are never dropped silently: choosing another patient, "New patient", another
// screen or log off first ask inline (UnsavedBanner: Save / Discard / Keep editing, no dialog);
// an automatic log-off discards them and records that in the audit trail (gui.draft-discard).
// The list is one query (PatientService::overview) on the GUI thread: a clinic's few hundred
// patients take milliseconds.
#include "gui/station.hpp"
#include "gui/station_page.hpp"
#include "gui/unsaved_banner.hpp"

class QCheckBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QScrollArea;
class QSplitter;
class QTableView;

namespace ulel::app {

class FieldMessage;
class PatientEditor;
class PatientFilterProxy;
class PatientTableModel;

class PatientsPage : public UnsavedEditsPage {
  Q_OBJECT
 public:
  explicit PatientsPage(Station& station, QWidget* parent = nullptr);

  [[nodiscard]] QString title() const override;
  void retranslate() override;
  void activated() override;
  void tour(TourCamera& camera) override;
  [[nodiscard]] bool hasUnsavedChanges() const override;

  /// Re-reads the list from the database (keeps the selection where the patient is still listed).
  void refresh();
  [[nodiscard]] PatientTableModel* model() const noexcept { return model_; }
  [[nodiscard]] PatientFilterProxy* proxy() const noexcept { return proxy_; }
  [[nodiscard]] PatientEditor* editor() const noexcept { return editor_; }

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void selectPatient(std::optional<std::int64_t> id);
  void onSelectionChanged();
  void updateCount();
  /// What the banner says would be lost.
  [[nodiscard]] QString unsavedWhat() const override;
  /// At log-off with unsaved edits: they are discarded, and the audit trail says so.
  void discardAtLogOff(LogOffReason reason);

  QLabel* heading_ = nullptr;
  QLineEdit* search_ = nullptr;
  QCheckBox* show_archived_ = nullptr;
  QPushButton* new_patient_ = nullptr;
  QTableView* table_ = nullptr;
  QLabel* count_ = nullptr;
  FieldMessage* list_message_ = nullptr;
  QSplitter* splitter_ = nullptr;
  QScrollArea* scroll_ = nullptr;
  PatientTableModel* model_ = nullptr;
  PatientFilterProxy* proxy_ = nullptr;
  PatientEditor* editor_ = nullptr;
  bool selecting_ = false;  // a programmatic selection: do not reload the editor twice
};

}  // namespace ulel::app
