#pragma once
#include <cstdint>
#include <cstdio>
#include <string>

namespace ulel::hardware {

/// "0x%04X": object indices, statuswords and EMCY codes in the CAN robot's messages.
inline std::string hex(std::uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%04X", v);
  return b;
}

}  // namespace ulel::hardware
