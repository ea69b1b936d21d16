#pragma once
// The question a page asks when the therapist would leave unsaved edits (another screen, another
// record, log off): an inline banner above the form, never a dialog, so it covers nothing (not the
// emergency stop while a session runs) and blocks nothing. Save: the page's save; if it succeeds,
// what the therapist asked for happens. Discard: the edits go, then it happens. Keep editing: the
// edits stay and nothing happens. The banner says what would be lost; icon and text, not colour.
#include <QFrame>
#include <functional>

#include "gui/station_page.hpp"

class QLabel;
class QPushButton;

namespace ulel::app {

class UnsavedBanner : public QFrame {
  Q_OBJECT
 public:
  /// `save` returns false when it was refused (the form shows why; the banner stays).
  UnsavedBanner(std::function<bool()> save, std::function<void()> discard, QWidget* parent = nullptr);

  /// Shows the question about `what` (e.g. "the edits of patient P-1042"); `proceed` runs after a
  /// save or a discard. A second ask replaces the first one's `proceed`.
  void ask(const QString& what, std::function<void()> proceed);
  /// Hides the question and forgets its `proceed`.
  void dismiss();
  [[nodiscard]] bool asking() const noexcept { return asking_; }
  void retranslate();

 private:
  std::function<bool()> save_;
  std::function<void()> discard_;
  std::function<void()> proceed_;
  QString what_;
  bool asking_ = false;
  QLabel* icon_ = nullptr;
  QLabel* text_ = nullptr;
  QPushButton* save_button_ = nullptr;
  QPushButton* discard_button_ = nullptr;
  QPushButton* cancel_button_ = nullptr;
};

/// A page whose unsaved edits an UnsavedBanner guards (the patients' and the protocols' forms):
/// requestLeave() returns true when nothing would be lost, otherwise the banner asks about
/// unsavedWhat() and `proceed` follows a save or a discard.
class UnsavedEditsPage : public StationPage {
 public:
  using StationPage::StationPage;
  bool requestLeave(std::function<void()> proceed) final;

 protected:
  /// What would be lost, for the banner ("the edits of patient P-1042").
  [[nodiscard]] virtual QString unsavedWhat() const = 0;

  UnsavedBanner* unsaved_ = nullptr;  ///< made by the page
};

}  // namespace ulel::app
