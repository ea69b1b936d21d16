// Running one session from the command line: start it, turn SIGINT/SIGTERM into a
// controlled stop, print what was stored.
#include "cli/session_run.hpp"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <atomic>
#include <chrono>
#include <csignal>

#include "cli/cli_support.hpp"
#include "session/session_service.hpp"
#include "text/enum_text.hpp"
#include "text/event_text.hpp"
#include "text/joint_text.hpp"

namespace ulel::app {
namespace {

std::atomic<bool> g_stop_requested{false};  // set by SIGINT/SIGTERM during a session
extern "C" void onStopSignal(int) { g_stop_requested.store(true); }

/// SIGINT and SIGTERM request a controlled stop while it lives (both clock modes).
class StopSignals {
 public:
  StopSignals() {
    g_stop_requested.store(false);
    std::signal(SIGINT, onStopSignal);
    std::signal(SIGTERM, onStopSignal);
  }
  ~StopSignals() {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
};

QString report(std::int64_t id, const session::SessionSummary& s, const database::SessionRecord& rec) {
  QString t = Cli::tr("session %1: %2 after %3 s (%4 samples produced, %5 stored)\n")
                  .arg(id)
                  .arg(sessionStatusText(s.status))
                  .arg(s.duration_s, 0, 'f', 1)
                  .arg(s.samples)
                  .arg(rec.samples_stored);
  t += QStringLiteral("%1 %2 %3 %4 %5 %6 %7\n")
           .arg(Cli::tr("joint"), -9)
           .arg(QStringLiteral("RTE %"), 8)
           .arg(QStringLiteral("MCV N·m"), 9)
           .arg(QStringLiteral("τh RMS N·m"), 11)
           .arg(QStringLiteral("τh peak N·m"), 12)
           .arg(QStringLiteral("k N·m/rad"), 10)
           .arg(QStringLiteral("b N·m·s/rad"), 12);
  for (int j = 0; j < kJoints; ++j) {
    const auto& r = rec.joints[static_cast<size_t>(j)];
    auto num = [](const std::optional<double>& v, int w, int prec) {
      return v ? QStringLiteral("%1").arg(*v, w, 'f', prec) : QStringLiteral("%1").arg(QStringLiteral("—"), w);
    };
    t += QStringLiteral("%1 %2 %3 %4 %5 %6 %7\n")
             .arg(jointKey(j), -9)
             .arg(num(r.rte_percent, 8, 3), num(r.mcv_Nm, 9, 2), num(r.tau_h_rms_Nm, 11, 3),
                  num(r.tau_h_peak_Nm, 12, 3), num(r.stiffness_Nm_per_rad, 10, 3), num(r.viscosity_Nms_per_rad, 12, 4));
  }
  for (int j = 0; j < kJoints; ++j) {
    const auto& note = rec.joints[static_cast<size_t>(j)].passive_fit_note;
    if (note) t += Cli::tr("%1 passive resistance withheld: %2\n").arg(jointKey(j), QString::fromStdString(*note));
  }
  const auto& tm = s.timing;
  t += Cli::tr(
           "timing: %1 cycles, %2 overruns, wake-up latency p50/p99/p99.9/max %3/%4/%5/%6 µs, compute p50/max %7/%8 "
           "µs%9\n")
           .arg(tm.cycles)
           .arg(tm.overruns)
           .arg(tm.latency_p50_us, 0, 'f', 0)
           .arg(tm.latency_p99_us, 0, 'f', 0)
           .arg(tm.latency_p999_us, 0, 'f', 0)
           .arg(tm.latency_max_us, 0, 'f', 0)
           .arg(tm.compute_p50_us, 0, 'f', 1)
           .arg(tm.compute_max_us, 0, 'f', 1)
           .arg(tm.dropped_samples ? Cli::tr(", %1 telemetry samples dropped").arg(tm.dropped_samples) : QString());
  if (tm.dropped_events != 0) t += Cli::tr("events: %1 dropped (the event ring was full)\n").arg(tm.dropped_events);
  return t;
}

}  // namespace

int runSessionAndReport(database::Database& db, const Actor& actor, const SessionRequest& request, bool json) {
  SessionService service(db, actor, request);
  // From the moment the session's row exists, Ctrl-C and SIGTERM stop it under control.
  const StopSignals signals;
  (void)service.start();  // Ready: always accepted
  bool stop_posted = false;
  while (!service.waitUntilEnded(std::chrono::milliseconds(20))) {
    // A refused Stop (the session is already on its way out) needs no retry; a full mailbox does.
    if (g_stop_requested.load() && !stop_posted) stop_posted = service.stop() != session::CommandRefusal::MailboxFull;
  }
  const SessionOutcome outcome = service.finish();
  const std::int64_t session_id = outcome.session_id;
  const session::SessionSummary& summary = outcome.summary;
  const database::SessionRecord& rec = outcome.record;
  if (service.observerDefaulted())
    printErr(Cli::tr("note: the protocol names no observer; the device default '%1' estimates τh\n")
                 .arg(QString::fromStdString(service.observerName())));
  QJsonArray spasm_events;
  for (const auto& e : outcome.events) {
    if (e.kind != session::EventKind::SafetyTrip) continue;
    const bool spasm = e.message.rfind("spasm", 0) == 0 || e.message.rfind("torque-saturation", 0) == 0;
    if (!spasm) continue;
    QJsonObject o;
    o["t_s"] = e.t_s;
    o["joint"] = e.joint >= 0 && e.joint < kJoints ? QJsonValue(jointKey(e.joint)) : QJsonValue();
    o["value"] = e.value;
    o["limit"] = e.limit;
    o["message"] = QString::fromStdString(e.message);
    spasm_events.append(o);
    if (summary.status == session::SessionStatus::Completed)
      printErr(QStringLiteral("  t = %1 s: %2\n").arg(e.t_s, 0, 'f', 3).arg(app::eventText(e)));
  }
  if (summary.status != session::SessionStatus::Completed) {
    for (const auto& e : outcome.events)
      if (e.kind == session::EventKind::SafetyTrip || e.kind == session::EventKind::Transition)
        printErr(QStringLiteral("  t = %1 s: %2\n").arg(e.t_s, 0, 'f', 3).arg(app::eventText(e)));
  }
  if (json) {
    QJsonObject o;
    o["id"] = static_cast<double>(session_id);
    o["status"] = QString::fromLatin1(session::toString(summary.status));
    o["duration_s"] = summary.duration_s;
    o["rte_percent"] = toJson(summary.rte_percent);
    o["mcv_Nm"] = toJson(summary.mcv_Nm);
    o["tau_h_rms_Nm"] = toJson(summary.tau_h_rms_Nm);
    o["tau_h_peak_Nm"] = toJson(summary.tau_h_peak_Nm);
    o["samples"] = static_cast<double>(rec.samples_stored);
    o["overruns"] = static_cast<double>(summary.timing.overruns);
    o["observer"] = QString::fromStdString(service.observerName());
    o["spasm_trips"] = spasm_events;
    QJsonArray k, b, notes;
    auto optional = [](const std::optional<double>& v) { return v ? QJsonValue(*v) : QJsonValue(); };
    for (const auto& jr : rec.joints) {
      k.append(optional(jr.stiffness_Nm_per_rad));
      b.append(optional(jr.viscosity_Nms_per_rad));
      notes.append(jr.passive_fit_note ? QJsonValue(QString::fromStdString(*jr.passive_fit_note)) : QJsonValue());
    }
    o["stiffness_Nm_per_rad"] = k;
    o["viscosity_Nms_per_rad"] = b;
    o["passive_fit_note"] = notes;
    printOut(QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Indented)));
  } else {
    printOut(report(session_id, summary, rec));
  }
  return summary.status == session::SessionStatus::Completed ? 0 : 3;
}

}  // namespace ulel::app
