// A long real-time session with the GUI attached (issue 9: 30 minutes, RSS grows by < 10 MB, no
// telemetry sample dropped by the display path). The whole station window, as `ulel gui` builds
// it (offscreen), on a scratch database: a therapist logs in, the Run-session page starts a
// simulated-arm session of a long protocol (all three joints, sets of 10 cycles with rests, longer
// than the run) in the clinic's clock mode, real time at 1 kHz (not lockstep), and the page's own
// 30 ms timer drains the display telemetry into the live plots while the recorder stores every
// sample in SQLite. After the run the Stop button ends it, and the page stores the end.
//
// Measured: the process's resident set (/proc/self/statm) at the start of the session, after a
// warm-up (the first minute, or a tenth of a short run: Qt's caches, the SQLite page cache and the
// plots' buffers reach their working size), every minute, and at the end (before Stop); the
// display path's drops: samples the display tap dropped because the GUI did not drain in time
// (SessionService::droppedDisplaySamples()), gaps in the cycle numbers the plots received
// (LivePlot::missedSamples()), and the timing alarms the page raised; and samples shown against
// the session time elapsed × 100 Hz.
//
// One long iteration, so Google Benchmark's time column is the run's length; the figures are the
// counters. Duration: --minutes=N (default 30) or ULEL_BENCH_MINUTES; e.g. --minutes=2 for a
// quick check. Progress goes to stderr once a minute. BENCHMARKS.md records the figures.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QThread>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>
#include <string>

#include "access/access_control.hpp"
#include "gui/main_window.hpp"
#include "gui/session/live_plot.hpp"
#include "gui/session/session_alarms.hpp"
#include "gui/session/session_page.hpp"
#include "gui/station.hpp"
#include "gui/station_window.hpp"
#include "session/display_tap.hpp"
#include "ulel/angles.hpp"
#include "ulel/database/database.hpp"
#include "ulel/database/patients.hpp"
#include "ulel/database/protocols_store.hpp"
#include "ulel/protocols/protocol_file.hpp"

namespace {

using namespace ulel;

double g_minutes = 30.0;

/// Resident set size (MiB) from /proc/self/statm (second field, pages).
double rssMiB() {
  std::ifstream statm("/proc/self/statm");
  long long size = 0, resident = 0;
  statm >> size >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

/// Processes events (the page's timer runs in them) until pred() or timeout_ms.
bool runUntil(const std::function<bool()>& pred, qint64 timeout_ms) {
  QElapsedTimer t;
  t.start();
  while (!pred()) {
    if (t.elapsed() > timeout_ms) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    QThread::msleep(2);
  }
  return true;
}

/// All three joints together (the plots show 3 joints), sets of 10 cycles of the longest period
/// (12 s) with 10 s rests between them, enough sets for `minutes` plus two.
std::string longProtocol(double minutes) {
  protocols::Prescription pr;
  pr.id = "long-all-joints";
  pr.name = "All joints, long";
  pr.ordering = protocols::Ordering::Simultaneous;
  const double periods_s[kJoints] = {12.0, 9.0, 7.0};
  const double centres_deg[kJoints] = {30.0, 45.0, 0.0};
  for (int j = 0; j < kJoints; ++j) {
    protocols::JointMotion m = protocols::JointMotion::fromCentreAmplitude(degToRad(centres_deg[j]), degToRad(18.0));
    m.period_s = periods_s[j];
    pr.joints[static_cast<std::size_t>(j)] = m;
  }
  pr.repetitions = 10;
  pr.rest_between_sets_s = 10.0;
  const double set_s = 10 * 12.0 + 10.0;
  pr.sets = static_cast<int>(std::ceil((minutes + 2.0) * 60.0 / set_s));
  pr.rest_pose_rad = Vec3(degToRad(10.0), degToRad(45.0), 0.0);
  return protocols::serializeProtocol(pr);
}

void BM_GuiRealTimeSessionMemory(benchmark::State& state) {
  for (auto _ : state) {
    QTemporaryDir dir;
    const std::string db_path = dir.filePath(QStringLiteral("station.db")).toStdString();
    app::Station station(std::make_unique<database::Database>(db_path));
    auto& db = station.database();
    app::AccessControl access(db, database::PasswordCost::Minimum);
    const std::string password = "correct horse battery";
    (void)access.addAccount(app::Actor::setupMode(), {"admin", "Admin", password, database::Role::Admin});
    const app::Actor admin = access.login("admin", password);
    (void)access.addAccount(admin, {"anna", "Anna Martin", password, database::Role::Therapist});
    database::PatientData p;
    p.identifier = "P-LONG";
    p.name = "Long Session";
    p.height_m = 1.70;
    p.mass_kg = 68.0;
    const std::int64_t patient_id = database::PatientRepository(db).add(p);
    database::ProtocolStore(db).add("long-all-joints", "All joints, long", longProtocol(g_minutes));

    std::unique_ptr<app::MainWindow> window = app::buildStationWindow(station);
    window->resize(1280, 800);
    window->show();
    station.logIn(access.login("anna", password));
    app::SessionPage* page = nullptr;
    for (app::StationPage* pg : window->pages())
      if (auto* s = qobject_cast<app::SessionPage*>(pg)) page = s;
    if (page == nullptr || !window->showPage(page)) {
      state.SkipWithError("no session page");
      return;
    }
    page->setClockMode(session::ClockMode::WallClock);  // the clinic's clock (the default)
    page->activated();
    auto* patient = window->findChild<QComboBox*>(QStringLiteral("sessionPatient"));
    auto* protocol = window->findChild<QComboBox*>(QStringLiteral("sessionProtocol"));
    auto* start = window->findChild<QPushButton*>(QStringLiteral("sessionStart"));
    auto* stop = window->findChild<QPushButton*>(QStringLiteral("sessionStop"));
    if (!patient || !protocol || !start || !stop) {
      state.SkipWithError("session page widgets not found");
      return;
    }
    patient->setCurrentIndex(patient->findData(QVariant::fromValue<qlonglong>(patient_id)));
    protocol->setCurrentIndex(protocol->findData(QStringLiteral("long-all-joints")));
    if (!runUntil([&] { return !page->databaseCheckRunning() && start->isEnabled(); }, 60000)) {
      state.SkipWithError("the pre-check did not allow a start");
      return;
    }

    // The display path's counters, summed over the sessions of the run (a session the safety
    // supervisor ends early, e.g. the deadline watchdog on a loaded machine, is followed by a new
    // one: the GUI stays attached for the whole run; each such end is reported).
    std::uint64_t shown = 0, plot_missed = 0, tap_dropped = 0, events_dropped = 0;
    std::uint64_t cur_tap = 0, cur_events = 0;
    int timing_alarms = 0, cur_timing = 0, sessions = 0, early_ends = 0;
    double session_time_s = 0.0;
    const auto startOne = [&]() -> bool {
      if (!runUntil([&] { return !page->databaseCheckRunning() && start->isEnabled(); }, 60000)) return false;
      start->click();
      cur_tap = cur_events = 0;
      cur_timing = 0;
      // The page's session controller makes the service on its worker.
      (void)runUntil([&] { return !page->robotStarting(); }, 60000);
      return page->service() != nullptr;
    };
    const auto poll = [&] {
      if (app::SessionService* service = page->service()) {
        cur_tap = service->droppedDisplaySamples();
        cur_events = service->droppedDisplayEvents();
        cur_timing = page->alarms()->count(app::AlarmPriority::Timing);
      }
    };
    /// The page stored the end of the current session: add its counters.
    const auto account = [&](bool early) {
      shown += page->plot()->samplesShown();
      plot_missed += page->plot()->missedSamples();
      tap_dropped += cur_tap;
      events_dropped += cur_events;
      timing_alarms += cur_timing;
      ++sessions;
      if (!page->outcome()) return;
      const auto& o = *page->outcome();
      session_time_s += o.record.duration_s.value_or(0.0);
      std::fprintf(stderr, "session %lld: %s after %.1f s of session time%s\n", static_cast<long long>(o.session_id),
                   session::toString(o.record.status), o.record.duration_s.value_or(0.0),
                   early ? " (before the end of the run)" : "");
      for (const auto& e : o.events)
        if (e.kind != session::EventKind::Info)
          std::fprintf(stderr, "  event %.3f s %s: %s (value %g, limit %g)\n", e.t_s, e.code.c_str(), e.message.c_str(),
                       e.value, e.limit);
    };

    const double rss_start = rssMiB();
    if (!startOne()) {
      state.SkipWithError("the session did not start");
      return;
    }
    const qint64 run_ms = static_cast<qint64>(g_minutes * 60000.0);
    const qint64 warmup_ms = std::min<qint64>(60000, run_ms / 10);
    QElapsedTimer clock;
    clock.start();
    double rss_warm = -1.0, rss_max = 0.0;
    qint64 next_report_ms = 60000;
    while (clock.elapsed() < run_ms) {
      QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
      QThread::msleep(2);
      poll();
      if (page->service() == nullptr && page->outcome().has_value()) {
        account(true);
        ++early_ends;
        if (!startOne()) {
          state.SkipWithError("a new session did not start");
          return;
        }
      }
      if (rss_warm < 0.0 && clock.elapsed() >= warmup_ms) {
        rss_warm = rss_max = rssMiB();
        std::fprintf(stderr, "warm-up %.1f s: RSS %.1f MiB (start %.1f MiB)\n",
                     1e-3 * static_cast<double>(clock.elapsed()), rss_warm, rss_start);
      }
      if (clock.elapsed() >= next_report_ms) {
        const double rss = rssMiB();
        rss_max = std::max(rss_max, rss);
        std::fprintf(stderr, "%5.1f min: RSS %.1f MiB; this session: shown %llu, tap dropped %llu, plot missed %llu\n",
                     1e-3 * static_cast<double>(clock.elapsed()) / 60.0, rss,
                     static_cast<unsigned long long>(page->plot()->samplesShown()),
                     static_cast<unsigned long long>(cur_tap),
                     static_cast<unsigned long long>(page->plot()->missedSamples()));
        next_report_ms += 60000;
      }
    }
    const double rss_end = rssMiB();
    const double elapsed_s = 1e-3 * static_cast<double>(clock.elapsed());
    poll();
    stop->click();
    const bool stored = runUntil(
        [&] {
          poll();
          return page->service() == nullptr && page->outcome().has_value();
        },
        120000);
    if (stored) account(false);

    state.counters["minutes"] = elapsed_s / 60.0;
    state.counters["sessions"] = sessions;
    state.counters["early_ends"] = early_ends;
    state.counters["rss_start_MiB"] = rss_start;
    state.counters["rss_warm_MiB"] = rss_warm;
    state.counters["rss_end_MiB"] = rss_end;
    state.counters["rss_max_MiB"] = rss_max;
    state.counters["growth_after_warmup_MiB"] = rss_end - rss_warm;
    state.counters["growth_from_start_MiB"] = rss_end - rss_start;
    state.counters["samples_shown"] = static_cast<double>(shown);
    state.counters["samples_of_session_time"] = std::floor(session_time_s * app::kDisplayRate_Hz);
    state.counters["tap_dropped"] = static_cast<double>(tap_dropped);
    state.counters["tap_events_dropped"] = static_cast<double>(events_dropped);
    state.counters["plot_missed"] = static_cast<double>(plot_missed);
    state.counters["timing_alarms"] = timing_alarms;
    state.counters["last_end_stored"] = stored ? 1 : 0;
    std::fprintf(stderr,
                 "end %.2f min, %d session(s), %d ended before the run: RSS start %.1f, warm %.1f, end %.1f, max %.1f "
                 "MiB; growth after warm-up %.2f MiB; shown %llu of %.0f s of session time; tap dropped %llu, plot "
                 "missed %llu, events dropped %llu, timing alarms %d; last end stored: %s\n",
                 elapsed_s / 60.0, sessions, early_ends, rss_start, rss_warm, rss_end, rss_max, rss_end - rss_warm,
                 static_cast<unsigned long long>(shown), session_time_s, static_cast<unsigned long long>(tap_dropped),
                 static_cast<unsigned long long>(plot_missed), static_cast<unsigned long long>(events_dropped),
                 timing_alarms, stored ? "yes" : "no");
  }
}
BENCHMARK(BM_GuiRealTimeSessionMemory)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

/// Takes --minutes=N out of argv (Google Benchmark refuses flags it does not know).
void parseMinutes(int& argc, char** argv) {
  if (const char* env = std::getenv("ULEL_BENCH_MINUTES")) g_minutes = std::atof(env);
  int out = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--minutes=", 10) == 0) {
      g_minutes = std::atof(argv[i] + 10);
    } else {
      argv[out++] = argv[i];
    }
  }
  argc = out;
  if (!(g_minutes > 0.0)) {
    std::fprintf(stderr, "--minutes must be > 0\n");
    std::exit(2);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  parseMinutes(argc, argv);
  QStandardPaths::setTestModeEnabled(true);
  QApplication app(argc, argv);
  QTemporaryDir settings_dir;  // this run's settings alone (no user settings read or written)
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_dir.path());
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings_dir.path());
  QCoreApplication::setOrganizationName(QStringLiteral("ulel-bench"));
  QCoreApplication::setApplicationName(QStringLiteral("ulel"));
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
