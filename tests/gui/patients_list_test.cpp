// The patient list of the patients screen: search by id or name without regard to case,
// sorting by every column by what it means (dates, counts, trends), the figures of the
// overview (last session in the locale's format, sessions done, each joint's RTE and MCV trends as
// arrow icon and word),
// and the station's current patient following the selection both ways.
#include <QDate>
#include <QFileInfo>
#include <QHeaderView>
#include <QLocale>
#include <QTranslator>

#include "gui/patients/patient_table_model.hpp"
#include "patients_test_support.hpp"

namespace ulel::app::testing {
namespace {

using PatientsListTest = PatientsTest;

TEST_F(PatientsListTest, SearchFiltersByIdOrNameWithoutRegardToCase) {
  addPatient("P-001", "Jeanne Dupont");
  addPatient("P-002", "Marc Lefèvre");
  addPatient("Q-7", "Anne Petit");
  enter();
  ASSERT_EQ(shownColumn(0).size(), 3);
  auto* search = find<QLineEdit>(QStringLiteral("patientSearch"));
  ASSERT_NE(search, nullptr);
  QTest::keyClicks(search, QStringLiteral("DUP"));
  EXPECT_EQ(shownColumn(1), QStringList{QStringLiteral("Jeanne Dupont")});
  search->clear();
  QTest::keyClicks(search, QStringLiteral("p-00"));
  EXPECT_EQ(shownColumn(0), (QStringList{QStringLiteral("P-001"), QStringLiteral("P-002")}));
  search->clear();
  QTest::keyClicks(search, QStringLiteral("LEFÈVRE"));  // case folding beyond ASCII
  EXPECT_EQ(shownColumn(0), QStringList{QStringLiteral("P-002")});
  search->clear();
  QTest::keyClicks(search, QStringLiteral("zzz"));
  EXPECT_TRUE(shownColumn(0).isEmpty());
  EXPECT_TRUE(find<QLabel>(QStringLiteral("patientCount"))->text().contains(QStringLiteral("0 of 3")));
  search->clear();
  EXPECT_EQ(shownColumn(0).size(), 3);
}

TEST_F(PatientsListTest, ShowsTheOverviewAndSortsEveryColumnByWhatItMeans) {
  const std::int64_t ana = addPatient("P-001", "Zoé Martin");
  const std::int64_t bob = addPatient("P-002", "anne Petit");
  addPatient("P-003", "Marc Lefèvre");  // never seen
  // Ana: 3 completed (shoulder RTE 20 -> 10: down), last seen 2026-03-05 (a stopped session).
  addSession(ana, "2026-03-01T09:00:00.000Z", "completed", {20.0, 10.0, std::nullopt});
  addSession(ana, "2026-03-02T09:00:00.000Z", "completed", {15.0, 10.1, std::nullopt});
  addSession(ana, "2026-03-03T09:00:00.000Z", "completed", {10.0, 10.2, std::nullopt});
  addSession(ana, "2026-03-05T09:00:00.000Z", "stopped", {50.0, 50.0, 50.0});
  // Bob: 2 completed, shoulder RTE 10 -> 12 (up), last seen 2026-01-10.
  addSession(bob, "2026-01-09T09:00:00.000Z", "completed", {10.0, std::nullopt, std::nullopt});
  addSession(bob, "2026-01-10T09:00:00.000Z", "completed", {12.0, std::nullopt, std::nullopt});
  enter();

  using M = PatientTableModel;
  ASSERT_EQ(shownColumn(M::Identifier), (QStringList{"P-001", "P-002", "P-003"}));
  const QString march5 = QLocale().toString(QDate(2026, 3, 5), QLocale::ShortFormat);
  EXPECT_EQ(shownColumn(M::LastSession)[0], march5);
  EXPECT_EQ(shownColumn(M::LastSession)[2], QStringLiteral("never"));
  EXPECT_EQ(shownColumn(M::SessionsDone), (QStringList{"3", "2", "0"}));
  // The trend says it in words (and with an arrow icon), not by colour alone; lower is better.
  EXPECT_EQ(shownColumn(M::ShoulderTrend),
            (QStringList{"RTE better\nMCV n/a", "RTE worse\nMCV n/a", "RTE n/a\nMCV n/a"}));
  EXPECT_EQ(shownColumn(M::ElbowTrend)[0], QStringLiteral("RTE steady\nMCV n/a"));  // 10.1 -> 10.2: within 5 %

  QHeaderView* header = table()->horizontalHeader();
  const auto sortBy = [&](int column) {
    QTest::mouseClick(header->viewport(), Qt::LeftButton, {},
                      QPoint(header->sectionViewportPosition(column) + 5, header->height() / 2));
  };
  sortBy(M::Name);  // case-insensitive
  EXPECT_EQ(shownColumn(M::Name), (QStringList{"anne Petit", "Marc Lefèvre", "Zoé Martin"}));
  sortBy(M::Name);  // again: descending
  EXPECT_EQ(shownColumn(M::Name), (QStringList{"Zoé Martin", "Marc Lefèvre", "anne Petit"}));
  sortBy(M::SessionsDone);
  EXPECT_EQ(shownColumn(M::SessionsDone), (QStringList{"0", "2", "3"}));
  sortBy(M::LastSession);  // by date, not by the text of the date; never seen first
  EXPECT_EQ(shownColumn(M::Identifier), (QStringList{"P-003", "P-002", "P-001"}));
  sortBy(M::ShoulderTrend);  // improving first
  EXPECT_EQ(shownColumn(M::Identifier), (QStringList{"P-001", "P-002", "P-003"}));
  sortBy(M::Identifier);
  sortBy(M::Identifier);
  EXPECT_EQ(shownColumn(M::Identifier), (QStringList{"P-003", "P-002", "P-001"}));
}

TEST_F(PatientsListTest, EachJointShowsItsRteAndMcvTrendAsIconAndWordAndSortsByThem) {
  const std::int64_t ana = addPatient("P-001", "Zoé Martin");
  const std::int64_t bob = addPatient("P-002", "anne Petit");
  // Ana: the same RTE, elbow MCV 3.0 -> 2.4 N·m (down). Bob: elbow MCV 2.0 -> 2.5 (up).
  addSession(ana, "2026-03-01T09:00:00.000Z", "completed", {std::nullopt, 10.0, std::nullopt},
             {std::nullopt, 3.0, std::nullopt});
  addSession(ana, "2026-03-04T09:00:00.000Z", "completed", {std::nullopt, 10.0, std::nullopt},
             {std::nullopt, 2.4, std::nullopt});
  addSession(bob, "2026-03-02T09:00:00.000Z", "completed", {std::nullopt, 10.0, std::nullopt},
             {std::nullopt, 2.0, std::nullopt});
  addSession(bob, "2026-03-05T09:00:00.000Z", "completed", {std::nullopt, 10.0, std::nullopt},
             {std::nullopt, 2.5, std::nullopt});
  enter();
  using M = PatientTableModel;
  // The RTE's line is the RTE's, the MCV's the MCV's.
  EXPECT_EQ(shownColumn(M::ElbowTrend), (QStringList{"RTE steady\nMCV better", "RTE steady\nMCV worse"}));
  EXPECT_EQ(shownColumn(M::WristTrend), (QStringList{"RTE n/a\nMCV n/a", "RTE n/a\nMCV n/a"}));
  const QAbstractItemModel* m = table()->model();
  EXPECT_EQ(m->headerData(M::ElbowTrend, Qt::Horizontal).toString(), QStringLiteral("Elbow\ntrends"));
  EXPECT_EQ(page()->model()->trend(0, 1, M::TrendMetric::Mcv), database::RteTrend::Down);
  // Not by colour alone: every line has an icon and the word; down and up differ in their icon.
  const auto line = [&](int row, int column, int which) {
    return m->index(row, column).data(M::kTrendLinesRole).toList().at(which).value<TrendLine>();
  };
  const TrendLine down = line(0, M::ElbowTrend, 1), up = line(1, M::ElbowTrend, 1);
  ASSERT_FALSE(down.icon.isNull());
  ASSERT_FALSE(up.icon.isNull());
  EXPECT_EQ(down.text, QStringLiteral("MCV better"));
  EXPECT_EQ(up.text, QStringLiteral("MCV worse"));
  EXPECT_NE(down.icon.pixmap(16, 16).toImage(), up.icon.pixmap(16, 16).toImage());
  EXPECT_NE(down.colour, up.colour);  // and the colour repeats it
  EXPECT_FALSE(line(0, M::ShoulderTrend, 0).icon.isNull());
  EXPECT_FALSE(line(0, M::ShoulderTrend, 0).colour.isValid());  // no trend: the usual text colour
  EXPECT_TRUE(m->index(0, M::ElbowTrend).data(Qt::ToolTipRole).toString().contains(QStringLiteral("2.40 N·m")));
  EXPECT_TRUE(m->index(0, M::ElbowTrend).data(Qt::DecorationRole).isNull());  // the lines' icons only

  EXPECT_TRUE(table()->isSortingEnabled());
  table()->sortByColumn(M::Identifier, Qt::DescendingOrder);
  ASSERT_EQ(shownColumn(M::Identifier), (QStringList{"P-002", "P-001"}));
  table()->sortByColumn(M::ElbowTrend, Qt::AscendingOrder);  // better first (the same RTE: by the MCV)
  EXPECT_EQ(shownColumn(M::Identifier), (QStringList{"P-001", "P-002"}));
  table()->sortByColumn(M::ElbowTrend, Qt::DescendingOrder);
  EXPECT_EQ(shownColumn(M::Identifier), (QStringList{"P-002", "P-001"}));
}

TEST_F(PatientsListTest, SelectionAndTheStationsCurrentPatientFollowEachOther) {
  const std::int64_t a = addPatient("P-1", "Ana Example");
  const std::int64_t b = addPatient("P-2", "Marc Lefèvre");
  enter();
  EXPECT_FALSE(station_->currentPatient());
  clickRow(QStringLiteral("P-2"));
  EXPECT_EQ(station_->currentPatient(), b);
  EXPECT_EQ(find<QLineEdit>(QStringLiteral("nameEdit"))->text(), QStringLiteral("Marc Lefèvre"));
  station_->setCurrentPatient(a);  // another screen chose a patient
  EXPECT_EQ(find<QLineEdit>(QStringLiteral("nameEdit"))->text(), QStringLiteral("Ana Example"));
  const QModelIndexList selected = table()->selectionModel()->selectedRows();
  ASSERT_EQ(selected.size(), 1);
  EXPECT_EQ(selected[0].data().toString(), QStringLiteral("P-1"));
}

TEST_F(PatientsListTest, NobodyLoggedInSeesNoPatientAndLogOffForgetsTheSelection) {
  addPatient("P-1", "Ana Example");
  EXPECT_EQ(page()->model()->rowCount(), 0);
  enter();
  EXPECT_EQ(page()->model()->rowCount(), 1);
  clickRow(QStringLiteral("P-1"));
  ASSERT_TRUE(station_->logOff());
  EXPECT_EQ(page()->model()->rowCount(), 0);
  EXPECT_FALSE(station_->currentPatient());
}

TEST_F(PatientsListTest, SwitchingToFrenchRetranslatesTheListAndTheFormLive) {
  const std::int64_t ana = addPatient("P-1", "Ana Example");
  addSession(ana, "2026-03-01T09:00:00.000Z", "completed", {20.0, std::nullopt, std::nullopt});
  addSession(ana, "2026-03-08T09:00:00.000Z", "completed", {10.0, std::nullopt, std::nullopt});
  enter();
  clickRow(QStringLiteral("P-1"));
  // The French catalogue as built beside the ulel executable (the GUI embeds the same file).
  QTranslator french;
  ASSERT_TRUE(french.load(QFileInfo(QStringLiteral(ULEL_EXECUTABLE)).absolutePath() + QStringLiteral("/ulel_fr.qm")));
  const QLocale before;
  QLocale::setDefault(QLocale(QLocale::French, QLocale::France));
  ASSERT_TRUE(QCoreApplication::installTranslator(&french));  // every widget gets a LanguageChange
  QCoreApplication::processEvents();
  EXPECT_EQ(find<QPushButton>(QStringLiteral("newPatientButton"))->text(), QStringLiteral("Nouveau patient"));
  EXPECT_EQ(find<QPushButton>(QStringLiteral("patientSaveButton"))->text(), QStringLiteral("Enregistrer"));
  EXPECT_EQ(table()->model()->headerData(PatientTableModel::LastSession, Qt::Horizontal).toString(),
            QStringLiteral("Dernière\nséance"));
  EXPECT_EQ(shownColumn(PatientTableModel::ShoulderTrend), QStringList{QStringLiteral("RTE progrès\nMCV n.d.")});
  EXPECT_EQ(shownColumn(PatientTableModel::LastSession),
            QStringList{QLocale(QLocale::French, QLocale::France).toString(QDate(2026, 3, 8), QLocale::ShortFormat)});
  EXPECT_EQ(page()->title(), QStringLiteral("Patients"));
  if (const QString shots = qEnvironmentVariable("ULEL_TOUR_SHOTS"); !shots.isEmpty())
    QTest::qWait(100), window_->grab().save(shots + QStringLiteral("/patients-editor-fr.png"));
  QCoreApplication::removeTranslator(&french);
  QLocale::setDefault(before);
  QCoreApplication::processEvents();
  EXPECT_EQ(find<QPushButton>(QStringLiteral("patientSaveButton"))->text(), QStringLiteral("Save"));
}

}  // namespace
}  // namespace ulel::app::testing
