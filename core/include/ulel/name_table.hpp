#pragma once
// The tables of stable names (controllers, observers, robot backends, patient fields): each one
// an array of entries {kind, name, ...}. These look a kind or a name up in any of them, alike.
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace ulel {

/// One entry of a table: the kind, its stable name and an English one-line description (help texts).
template <class Kind>
struct NamedKind {
  Kind kind;
  std::string_view name;              ///< stable, NUL-terminated
  std::string_view description = {};  ///< English, for help texts; empty where there is none
};

/// The name of `kind` in `table`, or "unknown".
template <class Table, class Kind>
[[nodiscard]] constexpr std::string_view nameIn(const Table& table, Kind kind) noexcept {
  for (const auto& e : table) {
    if (e.kind == kind) return e.name;
  }
  return "unknown";
}

/// The kind named `name` in `table`; nullopt for a name not in it.
template <class Table>
[[nodiscard]] constexpr auto kindIn(const Table& table, std::string_view name) noexcept
    -> std::optional<std::remove_cvref_t<decltype(table[0].kind)>> {
  for (const auto& e : table) {
    if (e.name == name) return e.kind;
  }
  return std::nullopt;
}

/// The names of the kinds `keep` accepts, in the table's order, joined by ", ": for messages.
template <class Table, class Keep>
[[nodiscard]] std::string nameListOf(const Table& table, Keep keep) {
  std::string out;
  for (const auto& e : table) {
    if (keep(e.kind)) out.append(out.empty() ? "" : ", ").append(e.name);
  }
  return out;
}

template <class Table>
[[nodiscard]] std::string nameListOf(const Table& table) {
  return nameListOf(table, [](const auto&) { return true; });
}

}  // namespace ulel
