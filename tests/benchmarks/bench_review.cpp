// The review page opening a patient with 100 sessions until the trends are shown (issue 9:
// < 300 ms): the report query on the worker (its own read-only connection), then the six trend
// charts built and painted. The data is generated here: a patient and 100 completed sessions
// on 100 days with all six metrics on three joints (some withheld, as real fits are).
// Breakdown: the query alone, and the charts alone. Needs a QApplication (offscreen).
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QChart>
#include <QDateTime>
#include <QElapsedTimer>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <memory>

#include "access/access_control.hpp"
#include "gui/review/review_page.hpp"
#include "gui/review/trends_view.hpp"
#include "gui/station.hpp"
#include "report/report_data.hpp"
#include "report/trend_chart.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/patients.hpp"
#include "ulel/database/protocols_store.hpp"
#include "ulel/database/sessions.hpp"

namespace {

using namespace ulel;

struct Clinic {
  QTemporaryDir dir;
  QString path;
  std::int64_t patient_id = 0;
};

Clinic& clinic() {
  static Clinic c = [] {
    Clinic out;
    out.path = out.dir.filePath(QStringLiteral("bench.db"));
    database::Database db(out.path.toStdString());
    database::PatientData p;
    p.identifier = "B-100";
    p.name = "Benchmark Patient";
    out.patient_id = database::PatientRepository(db).add(p);
    database::ProtocolStore(db).add("bench", "Bench protocol", R"({"format": "ulel-protocol"})");
    database::SessionRepository sessions(db);
    const QDateTime first(QDate(2026, 1, 5), QTime(9, 0), Qt::UTC);
    for (int i = 0; i < 100; ++i) {
      database::NewSession s;
      s.patient_id = out.patient_id;
      s.protocol_id = "bench";
      s.started_at = first.addDays(i).toString(Qt::ISODate).toStdString();
      const std::int64_t id = sessions.create(s);
      for (int j = 0; j < kJoints; ++j) {
        database::JointResult r;
        r.rte_percent = 1.5 - 0.01 * i + 0.1 * j;
        r.mcv_Nm = 10.0 + 0.05 * i + j;
        r.tau_h_rms_Nm = 1.0 + 0.002 * i;
        r.tau_h_peak_Nm = 3.0 + 0.004 * i;
        if (i % 7 != 3) {  // every seventh fit withheld: gaps in the charts
          r.stiffness_Nm_per_rad = 0.9 - 0.001 * i;
          r.viscosity_Nms_per_rad = 0.05 + 0.0001 * i;
        } else {
          r.passive_fit_note = "low R²";
        }
        sessions.saveJointResult(id, j, r);
      }
      db.execute("UPDATE sessions SET status = 'completed', duration_s = 600, ended_at = started_at WHERE id = " +
                 std::to_string(id));
    }
    return out;
  }();
  return c;
}

void BM_ReviewOpenPatientWith100Sessions(benchmark::State& state) {
  Clinic& c = clinic();
  app::Station station(std::make_unique<database::Database>(c.path.toStdString()));
  station.logIn(app::Actor::setupMode());
  app::ReviewPage page(station);
  page.resize(1280, 800);
  page.show();
  bool shown = false;
  QObject::connect(&page, &app::ReviewPage::trendsShown, &page, [&shown] { shown = true; });
  for (auto _ : state) {
    shown = false;
    page.showPatient(c.patient_id);
    while (!shown) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    benchmark::DoNotOptimize(page.trends()->grab());  // the charts painted, as on screen
  }
  state.counters["sessions"] = 100;
}
BENCHMARK(BM_ReviewOpenPatientWith100Sessions)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReviewReportQuery100Sessions(benchmark::State& state) {
  Clinic& c = clinic();
  for (auto _ : state) benchmark::DoNotOptimize(app::report::loadReportData(c.path, c.patient_id));
}
BENCHMARK(BM_ReviewReportQuery100Sessions)->Unit(benchmark::kMillisecond);

void BM_ReviewBuildSixTrendCharts100Sessions(benchmark::State& state) {
  Clinic& c = clinic();
  const auto data = app::report::loadReportData(c.path, c.patient_id);
  for (auto _ : state)
    for (const auto m : app::report::kTrendMetrics) delete app::report::buildTrendChart(data.progress, m);
}
BENCHMARK(BM_ReviewBuildSixTrendCharts100Sessions)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QStandardPaths::setTestModeEnabled(true);
  QApplication app(argc, argv);
  QCoreApplication::setOrganizationName(QStringLiteral("ulel-bench"));
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
