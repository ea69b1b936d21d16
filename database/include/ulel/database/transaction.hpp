#pragma once
// RAII transaction: BEGIN IMMEDIATE (or a SAVEPOINT when already inside a
// transaction, so transactions nest); rolled back in the destructor unless
// commit() was called.
#include <string>

namespace ulel::database {

class Database;

class Transaction {
 public:
  explicit Transaction(Database& db);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;

  /// Makes the writes durable (or releases the savepoint). Throws DatabaseError.
  void commit();

 private:
  Database& db_;
  std::string savepoint_;  ///< empty: top-level BEGIN IMMEDIATE
  bool done_ = false;
};

}  // namespace ulel::database
