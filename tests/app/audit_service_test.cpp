// AuditService: listing, verifying and exporting the audit trail need ViewAudit (admins); a
// refused call writes nothing but its 'access.denied' row, and an export is itself audited.
#include <gtest/gtest.h>

#include "service_fixture.hpp"

namespace ulel::app::testing {
namespace {

class AuditServiceTest : public ServiceTest {};

TEST_F(AuditServiceTest, ATherapistMayNotReadTheTrail) {
  accounts();
  expectRefused("list", [&] { (void)s().audit().list(therapist_); });
  expectRefused("verify", [&] { (void)s().audit().verify(therapist_); });
  expectRefused("recordExport", [&] { s().audit().recordExport(therapist_, 3, "/tmp/audit.csv"); });
}

TEST_F(AuditServiceTest, AnAdminListsVerifiesAndTheExportIsRecorded) {
  accounts();
  const auto rows = s().audit().list(admin_);
  ASSERT_FALSE(rows.empty());
  AuditFilter mine;
  mine.actor = "nurse";
  for (const AuditEntry& e : s().audit().list(admin_, mine)) EXPECT_EQ(e.actor, std::optional<std::string>("nurse"));
  EXPECT_TRUE(s().audit().verify(admin_).intact());
  s().audit().recordExport(admin_, rows.size(), "/tmp/audit.csv");
  const auto after = s().audit().list(admin_);
  ASSERT_EQ(after.size(), rows.size() + 1);
  EXPECT_EQ(after.back().action, audit_action::kAuditExport);
  EXPECT_EQ(after.back().details, std::to_string(rows.size()) + " entries to /tmp/audit.csv");
  AuditFilter bad;
  bad.since = "yesterday";
  EXPECT_THROW((void)s().audit().list(admin_, bad), ValidationError);
}

}  // namespace
}  // namespace ulel::app::testing
