#pragma once
// The protocols screen. Left: the templates (shipped examples) and the stored protocols, the
// actions on them (new from a template, duplicate, import, export) and the current patient's
// assigned protocols (assign, unassign). Middle: the editor of every field, each issue shown next
// to its field in the CLI's words: refusals against the device (the save is refused, as
// `ulel protocol add` refuses it) and, for the patient chosen on the patients screen, the issues
// against that patient's prescribed range. Right: the live preview of q_d(t) and the speed.
//
// Stored protocols are never changed (sessions refer to them by id): they are shown read-only,
// and a change is a new protocol (duplicate). A new protocol not saved yet is never dropped
// silently: another row, import, another screen or log off first ask inline (UnsavedBanner);
// an automatic log-off discards it and records that in the audit trail (gui.draft-discard). Every action goes through
// ProtocolService (access control, the CLI's validation and store, audit rows with the actor). The file dialogs are
// non-blocking (QFileDialog::open) and the import/export buttons are disabled while a session runs.
//
// The page's code, by part: protocols_page.cpp (layout, texts), protocols_draft.cpp (what the editor holds:
// selection, new protocol, validation, save, discard, status), protocols_files.cpp (import, export),
// protocols_assignment.cpp (the current patient's protocols), protocols_page_tour.cpp (the screenshot tour).
#include <QPointer>
#include <memory>
#include <optional>

#include "gui/station.hpp"
#include "gui/station_page.hpp"
#include "gui/unsaved_banner.hpp"
#include "protocols/protocol_service.hpp"

class QFileDialog;
class QGridLayout;
class QScrollArea;
class QSplitter;
class QGroupBox;
class QLabel;
class QListWidget;
class QPushButton;
class QTableView;

namespace ulel::app {

class ProtocolEditor;
class ProtocolListModel;
class ProtocolPreview;

class ProtocolsPage : public UnsavedEditsPage {
  Q_OBJECT
 public:
  explicit ProtocolsPage(Station& station, QWidget* parent = nullptr);
  ~ProtocolsPage() override;

  [[nodiscard]] QString title() const override;
  void retranslate() override;
  void activated() override;
  void tour(TourCamera& camera) override;
  /// A new protocol that differs from what it started as, not saved yet.
  [[nodiscard]] bool hasUnsavedChanges() const override;

  [[nodiscard]] ProtocolEditor* editor() const noexcept { return editor_; }
  [[nodiscard]] ProtocolPreview* preview() const noexcept { return preview_; }
  [[nodiscard]] ProtocolListModel* model() const noexcept { return model_; }
  /// What the editor holds.
  enum class Draft { Nothing, Template, Stored, New };
  [[nodiscard]] Draft draft() const noexcept { return draft_; }
  /// Selects a row of the list (templates first, then the stored protocols).
  void selectRow(int row);

 protected:
  void resizeEvent(QResizeEvent* e) override;
  void showEvent(QShowEvent* e) override;

 private:
  /// The four list actions in a grid of `columns` (1 or 2) columns.
  void placeActions(int columns);
  /// The columns' minimum widths from their contents (after a language switch too).
  void updateMinimumWidths();
  /// Shares the width between list, editor and preview (until the therapist moves a handle).
  void fitColumns();
  void reload();
  void refreshPatient();
  void refreshActions();
  void loadRow(int row);
  void revalidate();
  void startNew(const protocols::Prescription& from, bool duplicate);
  bool save();
  /// Drops the new protocol (the editor shows nothing until a row is chosen).
  void discardDraft();
  [[nodiscard]] QString unsavedWhat() const override;
  void discardAtLogOff(LogOffReason reason);
  void openImportDialog();
  void openExportDialog();
  void importFile(const QString& path);
  void exportFile(const QString& path);
  void assign();
  void unassign();
  void showStatus(bool ok, const QString& text);
  [[nodiscard]] int selectedRow() const;
  [[nodiscard]] QString uniqueId(const QString& base) const;
  [[nodiscard]] QString describe(const std::exception& e) const;

  ProtocolService service_;
  ProtocolListModel* model_ = nullptr;
  QTableView* list_ = nullptr;
  QSplitter* split_ = nullptr;
  QScrollArea* scroll_ = nullptr;
  QGridLayout* actions_ = nullptr;
  int action_columns_ = 0;
  bool user_sized_ = false;
  QPushButton* use_template_ = nullptr;
  QPushButton* duplicate_ = nullptr;
  QPushButton* import_ = nullptr;
  QPushButton* export_ = nullptr;
  QGroupBox* patient_box_ = nullptr;
  QLabel* patient_ = nullptr;
  QListWidget* assigned_ = nullptr;
  QPushButton* assign_ = nullptr;
  QPushButton* unassign_ = nullptr;
  QLabel* draft_label_ = nullptr;
  QPushButton* save_ = nullptr;
  QLabel* status_icon_ = nullptr;
  QLabel* status_ = nullptr;
  ProtocolEditor* editor_ = nullptr;
  ProtocolPreview* preview_ = nullptr;
  QPointer<QFileDialog> dialog_;
  protocols::Prescription draft_start_;  ///< what the new protocol started as
  Draft draft_ = Draft::Nothing;
  QString draft_id_;  ///< the template's or stored protocol's id shown
  std::optional<database::Patient> patient_row_;
  protocols::PatientRange patient_range_;
  bool status_ok_ = true;
  QString status_text_;
};

}  // namespace ulel::app
