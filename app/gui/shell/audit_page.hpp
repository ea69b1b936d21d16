#pragma once
// The audit trail (admins only): the entries `ulel audit list` shows, and a Verify button that
// recomputes the hash chain and shows the verdict of `ulel audit verify` (intact with the head
// hash, or each edited, inserted or missing row). Reading and verifying the whole trail run on a
// StationWorker, off the GUI thread; the permission (ViewAudit) is checked by AccessControl.
#include "gui/station_page.hpp"

class QLabel;
class QProgressBar;
class QPushButton;
class QTableView;

namespace ulel::app {

class AuditModel;
class StationWorker;

class AuditPage : public StationPage {
  Q_OBJECT
 public:
  explicit AuditPage(Station& station, QWidget* parent = nullptr);
  [[nodiscard]] QString title() const override;
  [[nodiscard]] bool adminOnly() const override { return true; }
  void retranslate() override;
  void activated() override { reload(); }
  void tour(TourCamera& camera) override;

  [[nodiscard]] AuditModel* model() const noexcept { return model_; }
  [[nodiscard]] bool busy() const;
  /// The last verdict shown (empty before the first Verify).
  [[nodiscard]] QString verdict() const;

 private:
  void reload();
  void verify();

  AuditModel* model_ = nullptr;
  StationWorker* worker_ = nullptr;
  QLabel* heading_ = nullptr;
  QTableView* table_ = nullptr;
  QPushButton* refresh_ = nullptr;
  QPushButton* verify_ = nullptr;
  QLabel* verdict_icon_ = nullptr;
  QLabel* verdict_ = nullptr;
  QProgressBar* busy_bar_ = nullptr;
  bool reload_pending_ = false;
};

}  // namespace ulel::app
