#pragma once
// Emergency messages (CiA 301 §7.2.7): COB-ID 0x080 + node, 8 bytes:
//   bytes 0-1  emergency error code (little endian; CiA 301 table 21, CiA 402, EPOS4)
//   byte  2    error register (object 0x1001)
//   bytes 3-7  manufacturer-specific error field
// An error code of 0x0000 ("error reset or no error") tells that the device's
// errors have been cleared. Decoding is RT-safe; the text tables are static.
#include <linux/can.h>

#include <array>
#include <cstdint>
#include <optional>

namespace ulel::hardware::canopen {

/// Error register bits (0x1001, CiA 301 table 47).
enum ErrorRegisterBit : std::uint8_t {
  kErrGeneric = 0x01,
  kErrCurrent = 0x02,
  kErrVoltage = 0x04,
  kErrTemperature = 0x08,
  kErrCommunication = 0x10,
  kErrDeviceProfile = 0x20,
  kErrManufacturer = 0x80,
};

/// Emergency error codes the drives send and the master acts on.
inline constexpr std::uint16_t kPdoLengthError = 0x8210;            ///< CiA 301: PDO not processed, length error
inline constexpr std::uint16_t kHeartbeatConsumerError = 0x8130;    ///< CiA 301: life guard / heartbeat error
inline constexpr std::uint16_t kPositiveLimitSwitchError = 0x8A85;  ///< EPOS4 "positive limit switch error"
inline constexpr std::uint16_t kNegativeLimitSwitchError = 0x8A84;  ///< EPOS4 "negative limit switch error"

struct Emcy {
  std::uint8_t node = 0;
  std::uint16_t error_code = 0;
  std::uint8_t error_register = 0;
  std::array<std::uint8_t, 5> manufacturer{};
  [[nodiscard]] bool isErrorReset() const noexcept { return error_code == 0x0000; }
};

/// Decodes an EMCY frame from a node. nullopt for another COB-ID (0x080 itself is SYNC), an RTR,
/// or a frame shorter than 3 bytes; bytes 3-7 missing from a short frame read as 0.
[[nodiscard]] std::optional<Emcy> decodeEmcy(const can_frame& frame) noexcept;

/// Text of an emergency error code: the exact entry of the CiA 301 / CiA 402 / maxon EPOS4 table when
/// there is one, otherwise the CiA 301 class of its high byte(s) ("Current, device output side", ...),
/// otherwise "Unknown error code". Never nullptr. RT-safe.
[[nodiscard]] const char* describeEmcyErrorCode(std::uint16_t code) noexcept;

/// Names of the set error-register bits, comma-separated, into `buffer` (NUL-terminated, truncated to fit);
/// returns buffer. RT-safe.
const char* describeErrorRegister(std::uint8_t reg, char* buffer, std::size_t size) noexcept;

}  // namespace ulel::hardware::canopen
