#pragma once
// What the service tests share: the services of a scratch database file (Argon2 at its minimum
// cost), an admin 'boss' (the first account), a therapist 'nurse', and the check every refusal
// must pass: AccessDenied, one new 'access.denied' audit row, and nothing else written (the
// table the operation writes and the rest of the audit trail unchanged).
#include <gtest/gtest.h>

#include <QTemporaryDir>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "storage/station_services.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/statement.hpp"

namespace ulel::app::testing {

inline constexpr const char* kAdminPassword = "admin-password-1";
inline constexpr const char* kTherapistPassword = "therapist-password-1";

class ServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    services_ =
        std::make_unique<StationServices>(openStationDatabase(path(), DatabaseAccess::Write), PasswordCost::Minimum);
  }
  [[nodiscard]] QString path() const { return dir_.filePath(QStringLiteral("station.db")); }
  [[nodiscard]] StationServices& s() { return *services_; }

  /// Creates admin 'boss' and therapist 'nurse' (login required from then on).
  void accounts() {
    (void)s().accounts().add(Actor::setupMode(), {"boss", "The Boss", kAdminPassword, Role::Admin});
    admin_ = s().accounts().login("boss", kAdminPassword);
    (void)s().accounts().add(admin_, {"nurse", "Nora Nurse", kTherapistPassword, Role::Therapist});
    therapist_ = s().accounts().login("nurse", kTherapistPassword);
  }
  /// The therapist, disabled by the admin after logging in (a station left logged in).
  [[nodiscard]] Actor disabledTherapist() {
    s().accounts().setActive(admin_, "nurse", false);
    return therapist_;
  }

  [[nodiscard]] std::int64_t count(const std::string& sql) {
    database::Statement q(s().database(), sql);
    EXPECT_TRUE(q.step()) << sql;
    return q.columnInt64(0);
  }
  /// The first column of the first row of `sql` as text ("" for NULL): a table's contents in one value.
  [[nodiscard]] std::string snapshot(const std::string& sql) {
    database::Statement q(s().database(), sql);
    EXPECT_TRUE(q.step()) << sql;
    return q.columnOptionalText(0).value_or("");
  }
  [[nodiscard]] std::int64_t denials() {
    return count("SELECT COUNT(*) FROM audit_log WHERE action = 'access.denied'");
  }
  [[nodiscard]] std::int64_t otherAuditRows() {
    return count("SELECT COUNT(*) FROM audit_log WHERE action <> 'access.denied'");
  }

  /// fn must be refused with AccessDenied, audited once as 'access.denied', with nothing else
  /// written: `rows` (a snapshot() query of what fn would write) and the rest of the trail unchanged.
  void expectRefused(const char* what, const std::function<void()>& fn, const std::string& rows) {
    SCOPED_TRACE(what);
    const std::int64_t denied = denials(), others = otherAuditRows();
    const std::string written = snapshot(rows);
    EXPECT_THROW(fn(), AccessDenied);
    EXPECT_EQ(denials(), denied + 1);
    EXPECT_EQ(otherAuditRows(), others);
    EXPECT_EQ(snapshot(rows), written);
  }
  /// A read must be refused: AccessDenied, audited once, nothing else written.
  void expectRefused(const char* what, const std::function<void()>& fn) {
    expectRefused(what, fn, "SELECT 'reads write nothing'");
  }

  QTemporaryDir dir_;
  std::unique_ptr<StationServices> services_;
  Actor admin_ = Actor::setupMode();
  Actor therapist_ = Actor::setupMode();
};

}  // namespace ulel::app::testing
