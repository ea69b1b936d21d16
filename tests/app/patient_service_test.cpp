// PatientService: each operation checks its permission at the service (ViewPatients to read,
// ManagePatients to change), normalizes the identifier, writes and audits in one call; a refused
// call writes nothing but its 'access.denied' row.
#include <gtest/gtest.h>

#include "service_fixture.hpp"

namespace ulel::app::testing {
namespace {

constexpr const char* kPatients =
    "SELECT group_concat(identifier || '/' || name || '/' || coalesce(archived_at, '-'), '|') FROM patients";

PatientData patient(const std::string& identifier, const std::string& name) {
  PatientData d;
  d.identifier = identifier;
  d.name = name;
  return d;
}

class PatientServiceTest : public ServiceTest {};

TEST_F(PatientServiceTest, AddNormalizesTheIdentifierAndAuditsTheActor) {
  accounts();
  // NFC and trimmed: "  Cafe\u0301-1 " is stored as "Café-1" (composed), and found by any case.
  const std::int64_t id = s().patients().add(therapist_, patient("  Cafe\xCC\x81-1 ", "Ana"));
  const PatientRecord stored = s().patients().get(therapist_, id);
  EXPECT_EQ(stored.data.identifier, "Caf\xC3\xA9-1");
  EXPECT_EQ(s().patients().byIdentifier(therapist_, QStringLiteral(" CAFÉ-1")).id, id);
  EXPECT_EQ(count("SELECT COUNT(*) FROM audit_log WHERE action = 'patient.create' AND therapist_id = " +
                  std::to_string(*therapist_.therapistId())),
            1);
  // An edit that sets the identifier normalizes it too.
  const auto changed = s().patients().modify(therapist_, id, [](PatientData& d) { d.identifier = " P-2\t"; });
  EXPECT_EQ(changed, std::vector<std::string>{"identifier"});
  EXPECT_EQ(s().patients().get(therapist_, id).data.identifier, "P-2");
}

TEST_F(PatientServiceTest, ArchiveRestoreListAndOverviewFollowTheFilter) {
  accounts();
  const std::int64_t a = s().patients().add(therapist_, patient("P-1", "Ana"));
  (void)s().patients().add(therapist_, patient("P-2", "Bea"));
  s().patients().setArchived(therapist_, a, true);
  EXPECT_EQ(s().patients().list(therapist_).size(), 1U);
  EXPECT_EQ(s().patients().list(therapist_, PatientFilter::Archived).size(), 1U);
  EXPECT_EQ(s().patients().overview(therapist_, PatientFilter::All).size(), 2U);
  EXPECT_THROW(s().patients().setArchived(therapist_, a, true), ConstraintError);  // already archived
  s().patients().setArchived(therapist_, a, false);
  EXPECT_EQ(s().patients().list(therapist_).size(), 2U);
}

TEST_F(PatientServiceTest, EveryOperationRefusesAnActorWhoMayNotAndWritesNothing) {
  accounts();
  const std::int64_t id = s().patients().add(therapist_, patient("P-1", "Ana"));
  // Setup mode is over once login accounts exist: nobody unauthenticated reads or writes patients.
  const Actor nobody = Actor::setupMode();
  const Actor disabled = disabledTherapist();
  for (const Actor& by : {nobody, disabled}) {
    SCOPED_TRACE(by.name());
    expectRefused(
        "add", [&] { (void)s().patients().add(by, patient("P-9", "Zoe")); }, kPatients);
    expectRefused(
        "modify", [&] { (void)s().patients().modify(by, id, [](PatientData& d) { d.name = "Eve"; }); }, kPatients);
    expectRefused(
        "archive", [&] { s().patients().setArchived(by, id, true); }, kPatients);
    expectRefused("get", [&] { (void)s().patients().get(by, id); });
    expectRefused("byIdentifier", [&] { (void)s().patients().byIdentifier(by, QStringLiteral("P-1")); });
    expectRefused("list", [&] { (void)s().patients().list(by); });
    expectRefused("overview", [&] { (void)s().patients().overview(by); });
  }
}

TEST_F(PatientServiceTest, SetupModeMayDoEverythingUntilAnAccountExists) {
  const Actor setup = Actor::setupMode();
  const std::int64_t id = s().patients().add(setup, patient("P-1", "Ana"));
  EXPECT_EQ(s().patients().get(setup, id).data.name, "Ana");
  EXPECT_EQ(denials(), 0);
}

}  // namespace
}  // namespace ulel::app::testing
