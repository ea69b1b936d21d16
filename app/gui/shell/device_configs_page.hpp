#pragma once
// Device configurations (admins only), read-only: the built-in default and each configuration
// the sessions ran with (device_configs_model.hpp says why there is nothing to edit), with the
// selected one's joints in degrees and its other fields.
#include "gui/station_page.hpp"

class QLabel;
class QTableView;

namespace ulel::app {

class DeviceConfigsModel;
class DeviceJointsModel;

class DeviceConfigsPage : public StationPage {
  Q_OBJECT
 public:
  explicit DeviceConfigsPage(Station& station, QWidget* parent = nullptr);
  [[nodiscard]] QString title() const override;
  [[nodiscard]] bool adminOnly() const override { return true; }
  void retranslate() override;
  void activated() override { reload(); }
  [[nodiscard]] DeviceConfigsModel* model() const noexcept { return model_; }

 private:
  void reload();
  void showSelected();

  DeviceConfigsModel* model_ = nullptr;
  DeviceJointsModel* joints_ = nullptr;
  QLabel* heading_ = nullptr;
  QLabel* note_ = nullptr;
  QTableView* list_ = nullptr;
  QTableView* joint_table_ = nullptr;
  QLabel* details_ = nullptr;
  QLabel* message_ = nullptr;
};

}  // namespace ulel::app
