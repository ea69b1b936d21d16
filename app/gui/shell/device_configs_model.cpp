#include "gui/shell/device_configs_model.hpp"

#include <QLocale>

#include "text/error_text.hpp"
#include "text/joint_text.hpp"
#include "ulel/angles.hpp"
#include "ulel/hardware/device_config_file.hpp"

namespace ulel::app {

std::vector<DeviceConfigUse> deviceConfigUses(const std::vector<DeviceConfigSessions>& rows) {
  const std::string default_json = hardware::serializeDeviceConfig(model::defaultDeviceConfig());
  std::vector<DeviceConfigUse> uses;
  DeviceConfigUse builtin;
  builtin.builtin_default = true;
  builtin.config = model::defaultDeviceConfig();
  builtin.json = default_json;
  uses.push_back(builtin);
  for (const DeviceConfigSessions& row : rows) {
    DeviceConfigUse u;
    u.json = row.json;
    u.sessions = row.sessions;
    u.first_used = row.first_used;
    u.last_used = row.last_used;
    try {
      u.config = hardware::parseDeviceConfig(u.json);
    } catch (const hardware::DeviceConfigError& e) {
      u.problem = errorText(e);
    }
    // The same configuration as the built-in default (written out in full): counted on its row.
    if (u.config && hardware::serializeDeviceConfig(*u.config) == default_json) {
      DeviceConfigUse& d = uses.front();
      if (d.first_used.isEmpty() || u.first_used < d.first_used) d.first_used = u.first_used;
      if (u.last_used > d.last_used) d.last_used = u.last_used;
      d.sessions += u.sessions;
      continue;
    }
    uses.push_back(std::move(u));
  }
  return uses;
}

QVariant DeviceConfigsModel::data(const QModelIndex& index, int role) const {
  const DeviceConfigUse* u = rowAt(index.row());
  if (u == nullptr || role != Qt::DisplayRole) return {};
  switch (index.column()) {
    case Name:
      if (u->builtin_default) return tr("Built-in default (model card)");
      if (!u->config) return tr("Unreadable configuration: %1").arg(u->problem);
      return tr("Custom configuration %1").arg(index.row());
    case Sessions:
      return QLocale().toString(u->sessions);
    case FirstUsed:
      return u->first_used.isEmpty() ? QStringLiteral("-") : u->first_used;
    case LastUsed:
      return u->last_used.isEmpty() ? QStringLiteral("-") : u->last_used;
    default:
      return {};
  }
}

QVariant DeviceConfigsModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Name:
      return tr("Configuration");
    case Sessions:
      return tr("Sessions");
    case FirstUsed:
      return tr("First used (UTC)");
    case LastUsed:
      return tr("Last used (UTC)");
    default:
      return {};
  }
}

void DeviceJointsModel::setConfig(std::optional<model::DeviceConfig> config) {
  beginResetModel();
  config_ = std::move(config);
  endResetModel();
}

int DeviceJointsModel::rowCount(const QModelIndex& parent) const { return parent.isValid() || !config_ ? 0 : kJoints; }
int DeviceJointsModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : kColumns; }

QVariant DeviceJointsModel::data(const QModelIndex& index, int role) const {
  if (!config_ || !index.isValid() || index.row() >= kJoints) return {};
  if (role == Qt::TextAlignmentRole && index.column() != Joint)
    return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
  if (role != Qt::DisplayRole) return {};
  const model::JointSpec& j = config_->joints[static_cast<std::size_t>(index.row())];
  const QLocale l;
  switch (index.column()) {
    case Joint:
      return jointLabel(index.row());
    case MinDeg:
      return l.toString(radToDeg(j.q_min_rad), 'f', 1);
    case MaxDeg:
      return l.toString(radToDeg(j.q_max_rad), 'f', 1);
    case SpeedDegps:
      return l.toString(radToDeg(j.nominal_speed_radps), 'f', 1);
    case NominalTorque:
      return l.toString(j.nominal_torque_Nm, 'f', 2);
    case PeakTorque:
      return l.toString(j.peak_torque_Nm, 'f', 2);
    case Ratio:
      return l.toString(j.transmission_ratio, 'f', 1);
    default:
      return {};
  }
}

QVariant DeviceJointsModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Joint:
      return tr("Joint");
    case MinDeg:
      return tr("Limit low (°)");
    case MaxDeg:
      return tr("Limit high (°)");
    case SpeedDegps:
      return tr("Nominal speed (°/s)");
    case NominalTorque:
      return tr("Nominal torque (N·m)");
    case PeakTorque:
      return tr("Peak torque (N·m)");
    case Ratio:
      return tr("Transmission ratio");
    default:
      return {};
  }
}

void DeviceJointsModel::retranslate() {
  Q_EMIT headerDataChanged(Qt::Horizontal, 0, kColumns - 1);
  if (config_) Q_EMIT dataChanged(index(0, 0), index(kJoints - 1, kColumns - 1));
}

}  // namespace ulel::app
