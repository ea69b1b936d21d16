// The station at the smallest supported window, 1280×800 (issue 9: "layouts that resize cleanly
// from 1280×800"), in English and in French: the window's minimum size, with every page current,
// fits 800 px high (the shell included), and the patient list shows every column whole (the
// trends of every joint, no horizontal scroll bar).
#include <QAbstractItemDelegate>
#include <QHeaderView>
#include <QScrollBar>
#include <QStyleOptionViewItem>
#include <QTableView>
#include <QTest>
#include <algorithm>

#include "gui/patients/patient_table_model.hpp"
#include "gui/station_page.hpp"
#include "patients_test_support.hpp"

namespace ulel::app::testing {
namespace {

class ShellLayoutTest : public PatientsTest, public ::testing::WithParamInterface<const char*> {
 protected:
  void SetUp() override {
    PatientsTest::SetUp();
    StationSettings s = station_->settings();
    s.language = QString::fromLatin1(GetParam());
    station_->setSettings(s);  // the translator and the locale, as the settings page switches them
    QCoreApplication::processEvents();
  }
  void TearDown() override {
    StationSettings s = station_->settings();
    s.language = QStringLiteral("en");
    station_->setSettings(s);
    PatientsTest::TearDown();
  }

  /// Patients whose trend cells say every word there is (better, worse, steady, no trend).
  void seedTrends() {
    const std::int64_t a = addPatient("P-1042", "Louise Bernard");
    const std::int64_t b = addPatient("P-1057", "Marc Lefèvre");
    addPatient("P-1063", "Amina Diallo");
    const std::int64_t d = addPatient("P-1071", "Thomas Nguyen");
    addSession(a, "2026-03-01T09:00:00.000Z", "completed", {20.0, 10.0, 5.0}, {3.0, 2.0, 1.0});
    addSession(a, "2026-03-04T09:00:00.000Z", "completed", {10.0, 12.0, 5.1}, {2.0, 2.5, 1.0});
    addSession(b, "2026-03-02T09:00:00.000Z", "completed", {10.0, 20.0, std::nullopt}, {2.0, 3.0, std::nullopt});
    addSession(b, "2026-03-05T09:00:00.000Z", "completed", {12.0, 10.0, std::nullopt}, {2.05, 2.0, std::nullopt});
    addSession(d, "2026-03-05T09:00:00.000Z", "completed", {12.0, 10.0, 4.0}, {2.0, 2.0, 1.0});
  }
};

TEST_P(ShellLayoutTest, TheWindowsMinimumHeightFits800WithEveryPage) {
  seedTrends();
  enter();
  for (std::size_t i = 0; i < window_->pages().size(); ++i) {
    StationPage* page = window_->pages()[i];
    if (!window_->showPage(page)) continue;  // hidden for this actor
    page->activated();
    QCoreApplication::processEvents();
    EXPECT_LE(window_->minimumSizeHint().height(), 800)
        << "page " << page->objectName().toStdString() << " (" << GetParam() << "): minimum "
        << window_->minimumSizeHint().width() << "x" << window_->minimumSizeHint().height();
    EXPECT_LE(window_->minimumSizeHint().width(), 1280) << page->objectName().toStdString();
    EXPECT_LE(page->minimumSizeHint().height(), 800) << page->objectName().toStdString();
  }
}

TEST_P(ShellLayoutTest, ThePatientListShowsEveryColumnWholeAt1280x800) {
  seedTrends();
  enter();
  window_->resize(1280, 800);
  QTest::qWait(50);
  QCoreApplication::processEvents();
  ASSERT_EQ(window_->size(), QSize(1280, 800)) << "the window cannot be 1280×800";
  QTableView* t = table();
  ASSERT_NE(t, nullptr);
  QHeaderView* header = t->horizontalHeader();
  ASSERT_EQ(t->model()->rowCount(), 4);
  ASSERT_EQ(header->count(), PatientTableModel::ColumnCount);
  // Every joint's RTE and MCV trend is a column of the list.
  for (int j = 0; j < kJoints; ++j)
    EXPECT_EQ(PatientTableModel::jointOfColumn(PatientTableModel::ShoulderTrend + j), j);
  EXPECT_LE(header->length(), t->viewport()->width()) << GetParam();
  EXPECT_FALSE(t->horizontalScrollBar()->isVisible()) << GetParam();
  EXPECT_EQ(t->horizontalScrollBar()->maximum(), 0) << GetParam();
  for (int c = 0; c < header->count(); ++c) {
    EXPECT_FALSE(header->isSectionHidden(c));
    const int start = header->sectionViewportPosition(c);
    EXPECT_GE(start, 0) << "column " << c;
    EXPECT_LE(start + header->sectionSize(c), t->viewport()->width()) << "column " << c << " " << GetParam();
    // Whole: as wide as its widest cell and its header (nothing elided).
    int needed = 0;
    for (const QString& line : t->model()->headerData(c, Qt::Horizontal).toString().split(u'\n'))
      needed = std::max(needed, header->fontMetrics().horizontalAdvance(line) + 6);
    for (int row = 0; row < t->model()->rowCount(); ++row) {
      const QModelIndex index = t->model()->index(row, c);
      if (PatientTableModel::jointOfColumn(c) >= 0) {
        QStyleOptionViewItem option;
        option.font = t->font();
        needed = std::max(needed, t->itemDelegateForIndex(index)->sizeHint(option, index).width());
      } else {
        needed = std::max(needed, t->fontMetrics().horizontalAdvance(index.data().toString()) + 6);
      }
    }
    EXPECT_GE(header->sectionSize(c), needed) << "column " << c << " " << GetParam();
  }
  // A trend cell: each of its lines (the RTE's, the MCV's) has its own arrow icon and a word, and
  // no arrow character: the arrow is shown once.
  const QString arrows = QStringLiteral("↓↑→←↗↘");
  for (int row = 0; row < t->model()->rowCount(); ++row) {
    for (int c = PatientTableModel::ShoulderTrend; c <= PatientTableModel::WristTrend; ++c) {
      const QModelIndex index = t->model()->index(row, c);
      const QString text = index.data().toString();
      for (const QChar ch : arrows) EXPECT_FALSE(text.contains(ch)) << text.toStdString();
      const QVariantList lines = index.data(PatientTableModel::kTrendLinesRole).toList();
      ASSERT_EQ(lines.size(), 2);
      for (const QVariant& v : lines) {
        const auto line = v.value<TrendLine>();
        EXPECT_FALSE(line.icon.isNull());
        EXPECT_FALSE(line.text.isEmpty());
        EXPECT_TRUE(text.contains(line.text)) << text.toStdString();
      }
      EXPECT_TRUE(index.data(Qt::DecorationRole).isNull()) << "a second arrow, beside the lines' own";
    }
  }
  if (const QString shots = qEnvironmentVariable("ULEL_TOUR_SHOTS"); !shots.isEmpty())
    window_->grab().save(shots + QStringLiteral("/patients-1280-%1.png").arg(QString::fromLatin1(GetParam())));
}

INSTANTIATE_TEST_SUITE_P(Languages, ShellLayoutTest, ::testing::Values("en", "fr"));

}  // namespace
}  // namespace ulel::app::testing
