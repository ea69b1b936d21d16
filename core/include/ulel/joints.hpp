#pragma once
// The joints' names, the one table every module uses (protocol files, database columns,
// command lines, messages): "shoulder", "elbow", "wrist", in joint-index order. Translated
// display names are the front end's (app/text/joint_text).
#include <array>
#include <optional>
#include <string_view>

#include "ulel/types.hpp"

namespace ulel {

/// Stable names by joint index (0 shoulder, 1 elbow, 2 wrist). Each view is NUL-terminated.
inline constexpr std::array<std::string_view, kJoints> kJointNames{"shoulder", "elbow", "wrist"};

/// The joint index of a stable name; nullopt for anything else (case-sensitive).
[[nodiscard]] constexpr std::optional<int> jointIndex(std::string_view name) noexcept {
  for (int i = 0; i < kJoints; ++i) {
    if (kJointNames[static_cast<std::size_t>(i)] == name) return i;
  }
  return std::nullopt;
}

/// The stable name of a joint index, "unknown joint" out of range. NUL-terminated.
[[nodiscard]] constexpr std::string_view jointNameOf(int index) noexcept {
  return index >= 0 && index < kJoints ? kJointNames[static_cast<std::size_t>(index)]
                                       : std::string_view("unknown joint");
}

}  // namespace ulel
