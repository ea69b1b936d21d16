#pragma once
// The first four bytes every expedited/initiate SDO frame shares (CiA 301 §7.2.4.3): the
// command specifier, then the multiplexer (index LE16, sub-index). Used by the client for its
// requests and by the server for its responses. RT-safe (no allocation).
#include <linux/can.h>

#include <cstdint>

namespace ulel::hardware::canopen {

[[nodiscard]] inline can_frame sdoFrame(std::uint32_t cob_id, std::uint8_t cs, std::uint16_t index,
                                        std::uint8_t sub) noexcept {
  can_frame f{};
  f.can_id = cob_id;
  f.len = 8;
  f.data[0] = cs;
  f.data[1] = static_cast<std::uint8_t>(index & 0xFF);
  f.data[2] = static_cast<std::uint8_t>(index >> 8);
  f.data[3] = sub;
  return f;
}

}  // namespace ulel::hardware::canopen
