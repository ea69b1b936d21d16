#pragma once
// Device configurations, read-only. The station stores no device-configuration entity: a session
// runs with the built-in default (model::defaultDeviceConfig(), the model card's values) unless
// an admin runs it with a file (`ulel session run --config FILE`; hardware/examples/
// device-config.json is the default written out), and every session keeps the configuration it
// ran with (sessions.device_config_json). DeviceConfigsModel lists the built-in default and each
// distinct configuration the sessions used, with how many sessions and when; DeviceJointsModel
// shows one configuration's joints in the UI's units (degrees, degrees per second, N·m).
#include <QAbstractTableModel>
#include <QString>
#include <optional>
#include <vector>

#include "devices/device_approval_service.hpp"
#include "gui/rows_table_model.hpp"
#include "ulel/model/device_config.hpp"

namespace ulel::app {

struct DeviceConfigUse {
  bool builtin_default = false;  ///< the row of the built-in default (also counts the sessions that used it)
  std::optional<model::DeviceConfig> config;  ///< nullopt: the stored JSON does not parse (shown, not hidden)
  QString problem;                            ///< why it does not parse
  std::string json;                           ///< as stored
  long long sessions = 0;
  QString first_used, last_used;  ///< ISO-8601 UTC; empty if no session used it
};

/// The distinct configurations of the sessions (DeviceApprovalService::sessionsByConfig), the built-in
/// default first (with the sessions that ran on it written out in full).
[[nodiscard]] std::vector<DeviceConfigUse> deviceConfigUses(const std::vector<DeviceConfigSessions>& rows);

class DeviceConfigsModel : public RowsTableModel<DeviceConfigUse> {
  Q_OBJECT
 public:
  enum Column { Name, Sessions, FirstUsed, LastUsed, kColumns };
  explicit DeviceConfigsModel(QObject* parent = nullptr) : RowsTableModel(kColumns, parent) {}
  [[nodiscard]] QVariant data(const QModelIndex& index, int role) const override;
  [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
};

class DeviceJointsModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { Joint, MinDeg, MaxDeg, SpeedDegps, NominalTorque, PeakTorque, Ratio, kColumns };
  using QAbstractTableModel::QAbstractTableModel;
  void setConfig(std::optional<model::DeviceConfig> config);
  [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
  [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
  [[nodiscard]] QVariant data(const QModelIndex& index, int role) const override;
  [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
  void retranslate();

 private:
  std::optional<model::DeviceConfig> config_;
};

}  // namespace ulel::app
