// Patients: round trip, and bad input refused with a clear message and nothing written.
#include <gtest/gtest.h>

#include <limits>

#include "database_fixtures.hpp"
#include "ulel/database/error.hpp"

namespace ulel::database {
namespace {

template <typename E>
std::string messageOf(const auto& fn) {
  try {
    fn();
  } catch (const E& e) {
    return e.what();
  }
  return "<no exception>";
}

TEST(Patients, AddGetRoundTrip) {
  Database db(":memory:");
  PatientRepository repo(db);
  const PatientData in = testing::examplePatient();
  const std::int64_t id = repo.add(in);
  const Patient out = repo.get(id);
  EXPECT_EQ(out.id, id);
  EXPECT_EQ(out.data.identifier, in.identifier);
  EXPECT_EQ(out.data.name, in.name);
  EXPECT_EQ(out.data.birth_date, in.birth_date);
  EXPECT_EQ(out.data.sex, Sex::Female);
  EXPECT_EQ(out.data.height_m, 1.68);
  EXPECT_EQ(out.data.mass_kg, 64.5);
  EXPECT_EQ(out.data.affected_side, AffectedSide::Right);
  EXPECT_FALSE(out.data.prescribed_range[0].has_value());
  ASSERT_TRUE(out.data.prescribed_range[1].has_value());
  EXPECT_EQ(out.data.prescribed_range[1]->min_rad, 0.2);
  EXPECT_EQ(out.data.prescribed_range[1]->max_rad, 1.9);
  EXPECT_FALSE(out.data.prescribed_range[2].has_value());
  EXPECT_EQ(out.data.notes, in.notes);
  EXPECT_EQ(out.created_at.size(), 24U);  // 2026-12-13T12:20:53.123Z
  EXPECT_EQ(repo.getByIdentifier("P-001").id, id);
}

TEST(Patients, SpasmSensitivityIsStoredAndDefaultsToMedium) {
  Database db(":memory:");
  PatientRepository repo(db);
  PatientData d = testing::examplePatient();
  EXPECT_EQ(repo.get(repo.add(d)).data.spasm_sensitivity, session::SpasmSensitivity::Medium);
  for (auto s : {session::SpasmSensitivity::Low, session::SpasmSensitivity::High}) {
    d.identifier = std::string("S-") + session::toString(s);
    d.spasm_sensitivity = s;
    const std::int64_t id = repo.add(d);
    EXPECT_EQ(repo.get(id).data.spasm_sensitivity, s);
  }
  // The schema refuses anything else, even written behind the repository's back.
  EXPECT_THROW(db.execute("UPDATE patients SET spasm_sensitivity = 'extreme'"), ConstraintError);
}

TEST(Patients, ListIsOrderedByIdentifier) {
  Database db(":memory:");
  PatientRepository repo(db);
  repo.add(testing::examplePatient("P-003"));
  repo.add(testing::examplePatient("P-001"));
  repo.add(testing::examplePatient("P-002"));
  const auto all = repo.list();
  ASSERT_EQ(all.size(), 3U);
  EXPECT_EQ(all[0].data.identifier, "P-001");
  EXPECT_EQ(all[2].data.identifier, "P-003");
}

TEST(Patients, UnknownIdIsClearError) {
  Database db(":memory:");
  PatientRepository repo(db);
  EXPECT_EQ(messageOf<NotFoundError>([&] { (void)repo.get(42); }), "no patient with id 42");
  EXPECT_EQ(messageOf<NotFoundError>([&] { (void)repo.getByIdentifier("X"); }), "no patient with identifier 'X'");
}

TEST(Patients, DuplicateIdentifierRefusedAndNothingChanged) {
  Database db(":memory:");
  PatientRepository repo(db);
  repo.add(testing::examplePatient());
  PatientData again = testing::examplePatient();
  again.name = "Someone Else";
  EXPECT_EQ(messageOf<ConstraintError>([&] { repo.add(again); }), "a patient with identifier 'P-001' already exists");
  const auto all = repo.list();
  ASSERT_EQ(all.size(), 1U);
  EXPECT_EQ(all[0].data.name, "Ana Example");
}

TEST(Patients, InvalidValuesRefusedNamingTheFieldAndNothingWritten) {
  Database db(":memory:");
  PatientRepository repo(db);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* expected_fragment;
    void (*mutate)(PatientData&);
  };
  const Case cases[] = {
      {"patient height", [](PatientData& p) { p.height_m = -1.70; }},
      {"patient height", [](PatientData& p) { p.height_m = std::numeric_limits<double>::infinity(); }},
      {"patient mass", [](PatientData& p) { p.mass_kg = std::numeric_limits<double>::quiet_NaN(); }},
      {"patient mass", [](PatientData& p) { p.mass_kg = 0.0; }},
      {"identifier", [](PatientData& p) { p.identifier.clear(); }},
      {"name", [](PatientData& p) { p.name.clear(); }},
      {"patient birth date", [](PatientData& p) { p.birth_date = "1961-02-30"; }},
      {"elbow prescribed range min",
       [](PatientData& p) {
         p.prescribed_range[1] = JointRange{1.5, 0.5};
       }},
      {"wrist prescribed range",
       [](PatientData& p) {
         p.prescribed_range[2] = JointRange{-0.5, 20.0};
       }},
  };
  (void)nan;
  for (const Case& c : cases) {
    PatientData p = testing::examplePatient();
    c.mutate(p);
    const std::string msg = messageOf<ValidationError>([&] { repo.add(p); });
    EXPECT_NE(msg.find(c.expected_fragment), std::string::npos)
        << "expected '" << c.expected_fragment << "' in: " << msg;
  }
  EXPECT_TRUE(repo.list().empty());
}

TEST(Patients, SchemaChecksBackUpTheValidation) {
  Database db(":memory:");
  EXPECT_THROW(db.execute("INSERT INTO patients (identifier, name, sex, affected_side, height_m) VALUES ('A', 'B', "
                          "'female', 'left', -1.0)"),
               ConstraintError);
  EXPECT_THROW(db.execute("INSERT INTO patients (identifier, name, sex, affected_side) VALUES ('A', 'B', 'robot', "
                          "'left')"),
               ConstraintError);
  EXPECT_TRUE(PatientRepository(db).list().empty());
}

}  // namespace
}  // namespace ulel::database
