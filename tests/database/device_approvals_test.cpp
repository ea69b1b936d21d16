// Schema version 11: device configurations an admin approved for sessions (device_approvals.hpp):
// approved once each, audited once, refused input changes nothing, and a version-10 file migrated
// with its data kept.
#include "ulel/database/device_approvals.hpp"

#include <gtest/gtest.h>

#include "database_fixtures.hpp"
#include "ulel/database/audit.hpp"
#include "ulel/database/error.hpp"
#include "ulel/database/statement.hpp"
#include "ulel/database/therapists.hpp"

namespace ulel::database {
namespace {

std::int64_t approvalAudits(Database& db) {
  Statement q(db, "SELECT count(*) FROM audit_log WHERE action = ?1");
  q.bindText(1, audit_action::kDeviceConfigApprove).step();
  return q.columnInt64(0);
}

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const ValidationError& e) {
    return e.code() + ":" + std::get<std::string>(e.params().at(0).value);
  }
  return "(no error)";
}

constexpr const char* kDocument = R"({"can":{"interface":"can0"},"format":"ulel-device-config","version":1})";

TEST(DeviceApprovals, ADocumentIsApprovedOnceWithWhoAndWhen) {
  Database db(":memory:");
  DeviceApprovals approvals(db);
  EXPECT_FALSE(approvals.isApproved(kDocument));
  const std::int64_t admin = TherapistRepository(db, PasswordCost::Minimum)
                                 .create("boss", "The Boss", "correct horse battery", Role::Admin, std::nullopt);
  EXPECT_TRUE(approvals.approve(kDocument, admin));
  EXPECT_TRUE(approvals.isApproved(kDocument));
  EXPECT_FALSE(approvals.approve(kDocument, admin)) << "the same document again: nothing new";
  EXPECT_EQ(approvalAudits(db), 1);
  const auto all = approvals.list();
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].document, kDocument);
  EXPECT_EQ(all[0].approved_by, admin);
  EXPECT_EQ(all[0].approved_at.size(), 24u) << all[0].approved_at;  // 2026-12-24T15:40:00.000Z
  // Any other text is another document: one changed value is not approved.
  const std::string edited = R"({"can":{"interface":"can1"},"format":"ulel-device-config","version":1})";
  EXPECT_FALSE(approvals.isApproved(edited));
  EXPECT_FALSE(approvals.isApproved(""));
}

TEST(DeviceApprovals, RefusedDocumentsChangeNothing) {
  Database db(":memory:");
  DeviceApprovals approvals(db);
  EXPECT_EQ(refusal([&] { (void)approvals.approve("", std::nullopt); }), "device_config.document.invalid:empty");
  const std::string huge(kMaxDeviceDocumentBytes + 1, ' ');
  EXPECT_EQ(refusal([&] { (void)approvals.approve(huge, std::nullopt); }), "device_config.document.invalid:too_long");
  EXPECT_TRUE(approvals.list().empty());
  EXPECT_EQ(approvalAudits(db), 0);
  EXPECT_THROW(db.execute("INSERT INTO approved_device_configs (document) VALUES ('')"), DatabaseError);
}

TEST(SchemaVersion11, AVersion10DatabaseIsMigratedWithItsDataKept) {
  testing::TempDir dir;
  const std::string path = dir.file("v10.db");
  std::int64_t patient = 0;
  {
    Database db(path);  // today's schema, taken back to version 10 by hand
    patient = testing::populate(db);
    db.execute("DROP TABLE approved_device_configs; PRAGMA user_version = 10");
  }
  Database db(path);
  EXPECT_EQ(db.schemaVersion(), Database::kSchemaVersion);
  EXPECT_GT(patient, 0);
  Statement q(db, "SELECT count(*) FROM patients");
  ASSERT_TRUE(q.step());
  EXPECT_GE(q.columnInt64(0), 1);
  DeviceApprovals approvals(db);
  EXPECT_TRUE(approvals.list().empty());
  EXPECT_TRUE(approvals.approve(kDocument, std::nullopt));
  EXPECT_TRUE(approvals.isApproved(kDocument));
}

}  // namespace
}  // namespace ulel::database
