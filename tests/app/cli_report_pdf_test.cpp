// `ulel report --patient ID --pdf FILE`, the real executable: the PDF (read back with poppler's
// pdftotext) holds the patient and every session's row with the numbers `ulel report --json`
// prints; bad input (an unknown patient, a directory, a missing folder) exits 2 with a clear
// message and leaves no file behind; an existing report is replaced whole.
#include <gtest/gtest.h>

#include <QLocale>
#include <QString>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace ulel::test {
namespace {

using nlohmann::json;

std::string pdfToText(const std::string& pdf) {
  std::string out;
  FILE* p = ::popen(("pdftotext -layout '" + pdf + "' - 2>/dev/null").c_str(), "r");
  if (p == nullptr) return out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  ::pclose(p);
  return out;
}

std::string simplified(const std::string& s) { return QString::fromStdString(s).simplified().toStdString(); }

class CliReportPdfTest : public CliFixture {
 protected:
  void SetUp() override {
    CliFixture::SetUp();
    const auto a = ulel({"patient", "add", "--id", "PDF-1", "--name", "Marguerite Pdf-Test", "--height", "1.62",
                         "--mass", "58", "--notes", "Reports fatigue after 10 minutes."});
    ASSERT_EQ(a.exit_code, 0) << a.err;
    const auto p = ulel({"protocol", "add", "--id", "short", "--name", "Short elbow", "--joint", "elbow:30:80:8",
                         "--repetitions", "1"});
    ASSERT_EQ(p.exit_code, 0) << p.err;
    for (int i = 0; i < 2; ++i) {
      const auto r = ulel({"session", "run", "--patient", "PDF-1", "--protocol", "short"});
      ASSERT_EQ(r.exit_code, 0) << r.err;
    }
  }
  std::vector<std::filesystem::path> filesIn(const std::string& dir) const {
    std::vector<std::filesystem::path> out;
    for (const auto& e : std::filesystem::directory_iterator(dir)) out.push_back(e.path().filename());
    return out;
  }
};

TEST_F(CliReportPdfTest, ThePdfHoldsThePatientAndEverySessionsRowAsTheJsonReport) {
  const std::string pdf = path("report.pdf");
  const auto r = ulel({"report", "--patient", "pdf-1", "--pdf", pdf});  // the identifier in any case
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(std::filesystem::is_regular_file(pdf));
  EXPECT_EQ(read(pdf).substr(0, 5), "%PDF-");
  const std::string text = simplified(pdfToText(pdf));
  ASSERT_FALSE(text.empty()) << "pdftotext failed";
  EXPECT_NE(text.find("Marguerite Pdf-Test"), std::string::npos) << text;
  EXPECT_NE(text.find("PDF-1"), std::string::npos);
  EXPECT_NE(text.find("Reports fatigue after 10 minutes."), std::string::npos);
  EXPECT_NE(text.find("Sessions (2)"), std::string::npos);

  // The same numbers as the JSON report, in the locale's format (the test runs under the C locale).
  const auto j = ulel({"report", "--patient", "PDF-1", "--json"});
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const json report = json::parse(j.out);
  ASSERT_EQ(report["sessions"].size(), 2u);
  const QLocale c = QLocale::c();
  int rows = 0;
  for (const auto& s : report["sessions"]) {
    EXPECT_NE(text.find("Short elbow · therapist: —"), std::string::npos);
    const std::string row = "elbow " + c.toString(s["rte_percent"][1].get<double>(), 'f', 3).toStdString() + " " +
                            c.toString(s["mcv_Nm"][1].get<double>(), 'f', 2).toStdString() + " " +
                            c.toString(s["tau_h_rms_Nm"][1].get<double>(), 'f', 3).toStdString() + " " +
                            c.toString(s["tau_h_peak_Nm"][1].get<double>(), 'f', 3).toStdString();
    EXPECT_NE(text.find(row), std::string::npos) << row << "\n" << text;
    ++rows;
  }
  EXPECT_EQ(rows, 2);
}

TEST_F(CliReportPdfTest, AnUnknownPatientExitsTwoAndWritesNoFile) {
  const std::string pdf = path("unknown.pdf");
  const auto r = ulel({"report", "--patient", "NOBODY", "--pdf", pdf});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("NOBODY"), std::string::npos) << r.err;
  EXPECT_FALSE(looksRaw(r.err)) << r.err;
  EXPECT_FALSE(std::filesystem::exists(pdf));
  for (const auto& f : filesIn(dir_)) EXPECT_EQ(f.string().find(".pdf"), std::string::npos) << f;
}

TEST_F(CliReportPdfTest, ADirectoryOrAMissingFolderIsRefusedWithExitTwo) {
  const std::string folder = path("reports");
  std::filesystem::create_directory(folder);
  const auto r = ulel({"report", "--patient", "PDF-1", "--pdf", folder});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::is_directory(folder));
  EXPECT_TRUE(std::filesystem::is_empty(folder));
  const auto m = ulel({"report", "--patient", "PDF-1", "--pdf", path("missing/report.pdf")});
  EXPECT_EQ(m.exit_code, 2);
  EXPECT_NE(m.err.find("cannot write"), std::string::npos) << m.err;
  EXPECT_FALSE(std::filesystem::exists(path("missing")));
  // A symbolic link is not followed (it could point anywhere).
  std::filesystem::create_symlink(path("elsewhere.pdf"), path("link.pdf"));
  const auto l = ulel({"report", "--patient", "PDF-1", "--pdf", path("link.pdf")});
  EXPECT_EQ(l.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(path("elsewhere.pdf")));
}

TEST_F(CliReportPdfTest, AnExistingReportIsReplacedWholeThroughATemporaryFile) {
  const std::string pdf = path("report.pdf");
  write(pdf, "an older report");
  const auto r = ulel({"report", "--patient", "PDF-1", "--pdf", pdf});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read(pdf).substr(0, 5), "%PDF-");
  for (const auto& f : filesIn(dir_))  // no temporary file left beside it
    EXPECT_TRUE(f == "report.pdf" || f.string().rfind("clinic.db", 0) == 0) << f;
}

}  // namespace
}  // namespace ulel::test
