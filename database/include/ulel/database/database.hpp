#pragma once
// One SQLite connection to the ULEL database (a file or ":memory:").
//
// Opening: the file must be a ULEL database (kApplicationId, below) or empty; then
// foreign keys ON, WAL journal (file databases), busy timeout, then the
// numbered schema migrations (schema.hpp) are applied in order, each in its own
// transaction, and PRAGMA user_version records the version reached. A file whose
// user_version is newer than kSchemaVersion is refused with SchemaVersionError
// before anything is written (not even the journal mode is changed).
// Finally, unless disabled, sessions still marked 'running' whose owner is gone
// (their recorder was killed, crashed, or never took a lease) are marked
// 'interrupted': end time = start + last committed sample time, and an 'info'
// event is added. A session whose lease is held (session_lease.hpp) is left
// alone, whichever process or connection holds it, so any number of readers and
// writers may open the database while sessions record. When no session is
// ownerless the open takes no write lock.
//
// A connection must be used by one thread at a time. Use one connection per
// thread (e.g. a dedicated one for the recorder); WAL lets readers run while the
// recorder writes.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;

namespace ulel::database {

enum class Synchronous {
  Normal,  ///< WAL + NORMAL: survives a process crash; an OS crash / power loss may lose the last commits
  Full,    ///< fsync of the WAL at every commit: commits survive power loss
};

struct DatabaseOptions {
  bool create_if_missing = true;
  /// SQLITE_OPEN_READONLY: nothing is written, not even the journal mode or a migration
  /// (a file with an older schema is opened as it is: check schemaVersion()), and running
  /// sessions are not marked. For commands that only read.
  bool read_only = false;
  std::chrono::milliseconds busy_timeout{5000};
  Synchronous synchronous = Synchronous::Full;
  /// Mark sessions left 'running' by an owner that is gone as 'interrupted'. Safe with
  /// live sessions (their leases are held); a recorder's own connection may skip it.
  bool mark_running_sessions_interrupted = true;

  /// A reader's connection to an existing file (a report, a worker's read): read-only, created never,
  /// no session marked.
  [[nodiscard]] static DatabaseOptions reader() {
    DatabaseOptions o;
    o.create_if_missing = false;
    o.read_only = true;
    o.mark_running_sessions_interrupted = false;
    return o;
  }
};

class Database {
 public:
  /// Schema version this build creates and understands (number of migrations).
  static constexpr int kSchemaVersion = 11;
  /// PRAGMA application_id of a ULEL database: 'ULEL' in ASCII. A file with another id, or
  /// with id 0 and tables that are not ULEL's, is refused with ForeignDatabaseError before
  /// anything is written; an empty file is marked when it is created, and a ULEL database of
  /// an older build (id 0, user_version >= 1, ULEL's tables) is adopted and marked.
  static constexpr std::int32_t kApplicationId = 0x554C454C;

  /// Throws DatabaseError (cannot open / migration failed) or SchemaVersionError.
  explicit Database(const std::string& path, const DatabaseOptions& options = {});
  ~Database();
  Database(Database&& other) noexcept;
  Database& operator=(Database&& other) noexcept;
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  /// Runs one or more SQL statements without results; throws DatabaseError with SQLite's message.
  void execute(const std::string& sql);
  [[nodiscard]] int schemaVersion() const;
  /// The connection cannot write (opened read-only, or the file or its directory is not writable).
  [[nodiscard]] bool readOnly() const;
  /// PRAGMA quick_check: nullopt if the file is sound, otherwise SQLite's first findings
  /// (a few lines). Reads the whole file; run it before a session, not in a loop.
  [[nodiscard]] std::optional<std::string> quickCheck() const;
  [[nodiscard]] std::int64_t lastInsertRowId() const;
  [[nodiscard]] int changes() const;
  [[nodiscard]] bool inTransaction() const;
  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  /// Ids of the sessions this connection marked 'interrupted' when it opened.
  [[nodiscard]] const std::vector<std::int64_t>& interruptedOnOpen() const noexcept { return interrupted_; }
  [[nodiscard]] sqlite3* handle() const noexcept { return db_; }

 private:
  void close() noexcept;
  void checkApplicationId(int user_version, bool read_only);
  void migrate();
  void markInterruptedSessions();

  sqlite3* db_ = nullptr;
  std::string path_;
  std::vector<std::int64_t> interrupted_;
};

/// Throws DatabaseError built from the connection's last error if rc is not SQLITE_OK/ROW/DONE.
void checkSqlite(sqlite3* db, int rc, const std::string& context);

}  // namespace ulel::database
