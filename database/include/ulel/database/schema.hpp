#pragma once
// The numbered schema migrations. Migration i (1-based) brings a database from
// user_version i-1 to i; Database applies the missing ones in order, each in
// its own transaction. Never edit a released migration: append a new one and
// bump Database::kSchemaVersion.
#include <span>

namespace ulel::database {

struct Migration {
  int version;              ///< user_version after this migration
  const char* description;  ///< one line, English
  const char* sql;          ///< statements executed in one transaction
};

/// All migrations, version 1..Database::kSchemaVersion in order.
[[nodiscard]] std::span<const Migration> schemaMigrations() noexcept;

}  // namespace ulel::database
