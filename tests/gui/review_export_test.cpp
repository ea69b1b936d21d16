// The review page's exports through its widgets: the PDF report (checked with poppler's
// pdftotext: the patient, the session table's rows and numbers, the notes), the sessions CSV
// (one row per session, the stored numbers), refusals that write nothing, and the audit row.
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QProgressBar>
#include <QRegularExpression>

#include "report/report_text.hpp"
#include "review_fixture.hpp"
#include "ulel/database/audit.hpp"

namespace ulel::app::testing {
namespace {

class ReviewExportTest : public ReviewTest {};

QString localDate(const std::string& stored) {
  const QDateTime at = QDateTime::fromString(QString::fromStdString(stored), Qt::ISODate);
  return QLocale().toString(at.toLocalTime(), QLocale::ShortFormat);
}

TEST_F(ReviewExportTest, PdfExportedThroughTheDialogHoldsThePatientAndEverySessionRow) {
  seedPatient();
  runSessions(3);
  ReviewPage* page = openReview();
  ASSERT_NE(page, nullptr);
  const QString pdf = dir_.filePath(QStringLiteral("progress.pdf"));
  ASSERT_TRUE(
      exportThroughDialog(page, QStringLiteral("reviewExportPdfButton"), QStringLiteral("reviewPdfFileDialog"), pdf));
  ASSERT_TRUE(QFileInfo(pdf).isFile());
  QFile f(pdf);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  EXPECT_TRUE(f.read(5) == "%PDF-");
  const QString text = pdfText(pdf);
  ASSERT_FALSE(text.isEmpty()) << "pdftotext failed";
  EXPECT_TRUE(text.contains(QStringLiteral("ULEL therapy station")));
  EXPECT_TRUE(text.contains(QString::fromUtf8(kName))) << text.toStdString();
  EXPECT_TRUE(text.contains(QStringLiteral("R-1")));
  EXPECT_TRUE(text.contains(QStringLiteral("Tolerates the full elbow range.")));  // the therapist's notes
  // Each session's heading row (date · protocol ...) and its elbow numbers, in the locale's format.
  const QString simplified = text.simplified();
  for (const auto& s : stored()) {
    const QString heading = localDate(s.started_at) + QStringLiteral(" · Short elbow");
    EXPECT_TRUE(simplified.contains(heading)) << heading.toStdString() << "\n" << text.toStdString();
    const auto& elbow = s.joints[1];
    ASSERT_TRUE(elbow.rte_percent && elbow.mcv_Nm && elbow.tau_h_rms_Nm && elbow.tau_h_peak_Nm);
    const QString row =
        QStringLiteral("elbow %1 %2 %3 %4")
            .arg(QLocale().toString(*elbow.rte_percent, 'f', 3), QLocale().toString(*elbow.mcv_Nm, 'f', 2),
                 QLocale().toString(*elbow.tau_h_rms_Nm, 'f', 3), QLocale().toString(*elbow.tau_h_peak_Nm, 'f', 3));
    EXPECT_TRUE(simplified.contains(row)) << row.toStdString() << "\n" << text.toStdString();
  }
  // The export is in the audit trail.
  bool audited = false;
  for (const auto& e : database::AuditLog(station_->database()).list())
    audited = audited || (e.action == "report.export" && e.subject == "patient:R-1" &&
                          e.details.find("PDF, 3 session(s)") != std::string::npos);
  EXPECT_TRUE(audited);
  // The progress bar went away with the work.
  EXPECT_FALSE(find<QProgressBar>(QStringLiteral("reviewProgress"))->isVisible());
}

TEST_F(ReviewExportTest, SessionsCsvHasOneRowPerSessionWithTheStoredNumbers) {
  seedPatient();
  runSessions(3);
  ReviewPage* page = openReview();
  ASSERT_NE(page, nullptr);
  const QString csv = dir_.filePath(QStringLiteral("sessions.csv"));
  ASSERT_TRUE(
      exportThroughDialog(page, QStringLiteral("reviewExportCsvButton"), QStringLiteral("reviewCsvFileDialog"), csv));
  QFile f(csv);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  const QStringList lines = QString::fromUtf8(f.readAll()).split(QStringLiteral("\r\n"), Qt::SkipEmptyParts);
  const auto sessions = stored();
  ASSERT_EQ(lines.size(), 1 + static_cast<qsizetype>(sessions.size()));
  const QStringList header = lines[0].split(QLatin1Char(','));
  const auto col = [&](const char* name) { return header.indexOf(QLatin1String(name)); };
  for (const char* name : {"session_id", "started_at", "status", "rte_percent_elbow", "mcv_Nm_elbow",
                           "tau_h_peak_Nm_elbow", "stiffness_Nm_per_rad_shoulder", "rte_percent_wrist"})
    ASSERT_GE(col(name), 0) << name;
  for (std::size_t i = 0; i < sessions.size(); ++i) {
    const QStringList fields = lines[static_cast<qsizetype>(i) + 1].split(QLatin1Char(','));
    ASSERT_EQ(fields.size(), header.size());
    const auto& s = sessions[i];
    EXPECT_EQ(fields[col("session_id")].toLongLong(), s.id);
    EXPECT_EQ(fields[col("started_at")].toStdString(), s.started_at);
    EXPECT_EQ(fields[col("status")], QStringLiteral("completed"));
    // Numbers read back to the very doubles stored.
    EXPECT_EQ(fields[col("rte_percent_elbow")].toDouble(), *s.joints[1].rte_percent);
    EXPECT_EQ(fields[col("mcv_Nm_elbow")].toDouble(), *s.joints[1].mcv_Nm);
    EXPECT_EQ(fields[col("tau_h_peak_Nm_elbow")].toDouble(), *s.joints[1].tau_h_peak_Nm);
    // A null stays empty (the wrist does not move: no RTE).
    EXPECT_EQ(s.joints[2].rte_percent.has_value(), !fields[col("rte_percent_wrist")].isEmpty());
  }
}

TEST_F(ReviewExportTest, ADirectoryOrAMissingFolderIsRefusedAndNothingIsWritten) {
  seedPatient();
  runSessions(1);
  ReviewPage* page = openReview();
  ASSERT_NE(page, nullptr);
  bool finished = false, ok = true;
  QString message;
  QObject::connect(page, &ReviewPage::exportFinished, page, [&](bool success, const QString& m) {
    finished = true;
    ok = success;
    message = m;
  });
  page->exportPdf(dir_.path());  // a directory
  ASSERT_TRUE(waitFor([&] { return finished; }));
  EXPECT_FALSE(ok);
  EXPECT_TRUE(message.contains(QStringLiteral("directory"))) << message.toStdString();
  EXPECT_TRUE(find<QLabel>(QStringLiteral("reviewStatus"))->text().contains(QStringLiteral("Not exported")));
  finished = false;
  const QString missing = dir_.filePath(QStringLiteral("no-such-folder/report.pdf"));
  page->exportPdf(missing);
  ASSERT_TRUE(waitFor([&] { return finished; }));
  EXPECT_FALSE(ok);
  EXPECT_FALSE(QFileInfo::exists(missing));
  // No temporary file left beside the database either.
  EXPECT_EQ(QDir(dir_.path()).entryList({QStringLiteral("*.pdf*")}, QDir::Files | QDir::Hidden).size(), 0);
}

TEST_F(ReviewExportTest, ExportsWaitWhileASessionRuns) {
  seedPatient();
  runSessions(1);
  ReviewPage* page = openReview();
  ASSERT_NE(page, nullptr);
  auto* pdf = find<QPushButton>(QStringLiteral("reviewExportPdfButton"));
  EXPECT_TRUE(pdf->isEnabled());
  SessionRequest r;
  r.patient_identifier = "R-1";
  r.protocol_id = "short-elbow";
  SessionService running(station_->database(), *station_->actor(), r);  // Ready: brakes on, no motion
  station_->setActiveSession(&running);
  EXPECT_FALSE(pdf->isEnabled());
  EXPECT_FALSE(find<QPushButton>(QStringLiteral("reviewExportCsvButton"))->isEnabled());
  QTest::mouseClick(pdf, Qt::LeftButton);
  EXPECT_EQ(page->findChild<QFileDialog*>(), nullptr);  // no dialog covers the e-stop
  station_->setActiveSession(nullptr);
  (void)running.finish();
  EXPECT_TRUE(pdf->isEnabled());
}

}  // namespace
}  // namespace ulel::app::testing
