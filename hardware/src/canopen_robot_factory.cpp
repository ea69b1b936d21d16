#include "ulel/hardware/canopen_robot_factory.hpp"

#include "ulel/hardware/canopen/cob_id.hpp"

namespace ulel::hardware {

std::vector<std::uint32_t> masterCobIds(const CanopenRobotConfig& config) {
  std::vector<std::uint32_t> ids;
  for (auto n : config.nodes) {
    ids.push_back(canopen::sdoResponseCobId(n));
    ids.push_back(canopen::tpdoCobId(1, n));
    ids.push_back(canopen::heartbeatCobId(n));
    ids.push_back(canopen::emcyCobId(n));
  }
  return ids;
}

std::unique_ptr<CanopenRobot> openCanopenRobot(const std::string& interface, const CanopenRobotConfig& config) {
  can::OpenOptions o;
  o.cob_ids = masterCobIds(config);
  return std::make_unique<CanopenRobot>(can::SocketCanTransport::open(interface, o), config);
}

std::unique_ptr<CanopenRobot> openCanopenRobot(const CanDeviceConfig& file, const std::string& interface_override,
                                               double period_override_s) {
  CanopenRobotConfig config = file.robot;
  if (period_override_s > 0.0) config.period_s = period_override_s;
  return openCanopenRobot(interface_override.empty() ? file.interface : interface_override, config);
}

}  // namespace ulel::hardware
