// ReportService: what the report, review, PDF and CSV pages read needs ViewReports, the clinic's
// identity ManageClinic to set; the workers' loaders check at once, on the caller's connection;
// a refused call writes nothing but its 'access.denied' row.
#include <gtest/gtest.h>

#include "service_fixture.hpp"

namespace ulel::app::testing {
namespace {

constexpr const char* kClinic = "SELECT group_concat(name || '/' || contact) FROM clinic";

class ReportServiceTest : public ServiceTest {
 protected:
  std::int64_t addPatient() {
    PatientData d;
    d.identifier = "P-1";
    d.name = "Ana";
    return s().patients().add(therapist_, d);
  }
};

TEST_F(ReportServiceTest, AnActorWithoutViewReportsReadsNothing) {
  accounts();
  const std::int64_t id = addPatient();
  const Actor disabled = disabledTherapist();
  expectRefused("requireMayView", [&] { s().reports().requireMayView(disabled); });
  expectRefused("patients", [&] { (void)s().reports().patients(disabled); });
  expectRefused("patientByIdentifier", [&] { (void)s().reports().patientByIdentifier(disabled, "P-1"); });
  expectRefused("progress", [&] { (void)s().reports().progress(disabled, id); });
  expectRefused("sessions", [&] { (void)s().reports().sessions(disabled, id); });
  expectRefused("reportData", [&] { (void)s().reports().reportData(disabled, id); });
  expectRefused("sessionDetail", [&] { (void)s().reports().sessionDetail(disabled, 1); });
  expectRefused("reportLoader", [&] { (void)s().reports().reportLoader(disabled, id); });
  expectRefused("sessionDetailLoader", [&] { (void)s().reports().sessionDetailLoader(disabled, 1); });
  expectRefused("recordExport", [&] { s().reports().recordExport(disabled, "patient:P-1", "PDF"); });
  expectRefused("clinic", [&] { (void)s().reports().clinic(disabled); });
}

TEST_F(ReportServiceTest, ATherapistReadsReportsButMayNotSetTheClinic) {
  accounts();
  const std::int64_t id = addPatient();
  EXPECT_EQ(s().reports().patientByIdentifier(therapist_, QStringLiteral(" p-1")).id, id);
  EXPECT_EQ(s().reports().progress(therapist_, id).patient.id, id);
  EXPECT_TRUE(s().reports().sessions(therapist_, id).empty());
  EXPECT_EQ(s().reports().reportLoader(therapist_, id)().progress.patient.data.identifier,
            "P-1");  // its own connection
  EXPECT_THROW((void)s().reports().sessionDetail(therapist_, 42), NotFoundError);
  s().reports().recordExport(therapist_, "patient:P-1", "PDF, 0 session(s)");
  EXPECT_EQ(count("SELECT COUNT(*) FROM audit_log WHERE action = 'report.export' AND subject = 'patient:P-1'"), 1);

  expectRefused(
      "setClinic", [&] { s().reports().setClinic(therapist_, [](ClinicIdentity& c) { c.name = "Mine"; }); }, kClinic);
  s().reports().setClinic(admin_, [](ClinicIdentity& c) { c = {"Clinic", "Street 1"}; });
  s().reports().setClinic(admin_, [](ClinicIdentity& c) { c.contact = "Street 2"; });  // the name stays
  const auto clinic = s().reports().clinic(therapist_);
  ASSERT_TRUE(clinic.has_value());
  EXPECT_EQ(clinic->identity.name, "Clinic");
  EXPECT_EQ(clinic->identity.contact, "Street 2");
}

}  // namespace
}  // namespace ulel::app::testing
