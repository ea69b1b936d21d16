#pragma once
// Blocking SDO transfers over the SocketCAN transport, for configuration and
// diagnostics (start-up PDO mapping, `hardware check`). Not RT: never call from
// the cyclic (RT) thread. Bounded: a transfer ends within (segments + 1) x timeout_ns
// (every server response restarts the timeout, see SdoClient); on a timeout the
// client sends the abort frame (0x05040000) before it returns.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ulel/hardware/can/socketcan_transport.hpp"
#include "ulel/hardware/canopen/sdo_client.hpp"

namespace ulel::hardware::canopen {

struct SdoTransferResult {
  SdoResult result = SdoResult::Idle;
  std::vector<std::uint8_t> data;  ///< the uploaded bytes (upload, Done)
  std::uint32_t abort_code = 0;
  std::string error;  ///< "" when Done; otherwise SdoClient::errorMessage() or the transport failure
  [[nodiscard]] bool ok() const noexcept { return result == SdoResult::Done; }
};

/// Frames that arrive during the transfer and are not its SDO response (heartbeats, EMCY, ...).
using OtherFrameHandler = std::function<void(const can::RxFrame&)>;

[[nodiscard]] SdoTransferResult sdoUpload(can::SocketCanTransport& bus, int node, std::uint16_t index, std::uint8_t sub,
                                          std::int64_t timeout_ns, const OtherFrameHandler& other = {});
[[nodiscard]] SdoTransferResult sdoDownload(can::SocketCanTransport& bus, int node, std::uint16_t index,
                                            std::uint8_t sub, std::vector<std::uint8_t> data, std::int64_t timeout_ns,
                                            const OtherFrameHandler& other = {});

}  // namespace ulel::hardware::canopen
