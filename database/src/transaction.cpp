#include "ulel/database/transaction.hpp"

#include "ulel/database/database.hpp"

namespace ulel::database {

Transaction::Transaction(Database& db) : db_(db) {
  if (db_.inTransaction()) {
    savepoint_ = "ulel_nested";  // SAVEPOINT names may repeat; ROLLBACK TO/RELEASE use the innermost
    db_.execute("SAVEPOINT " + savepoint_);
  } else {
    db_.execute("BEGIN IMMEDIATE");
  }
}

Transaction::~Transaction() {
  if (done_) return;
  try {
    if (savepoint_.empty()) {
      if (db_.inTransaction()) db_.execute("ROLLBACK");
    } else {
      db_.execute("ROLLBACK TO " + savepoint_);
      db_.execute("RELEASE " + savepoint_);
    }
  } catch (...) {
    // A destructor must not throw; SQLite already rolled back if the ROLLBACK itself failed.
  }
}

void Transaction::commit() {
  db_.execute(savepoint_.empty() ? std::string("COMMIT") : "RELEASE " + savepoint_);
  done_ = true;
}

}  // namespace ulel::database
