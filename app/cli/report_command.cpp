// `ulel report`: a patient's progress, session by session, and the trend across sessions.
#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <map>
#include <vector>

#include "cli/cli_support.hpp"
#include "cli/commands.hpp"
#include "cli/database_option.hpp"
#include "cli/login_option.hpp"
#include "cli/patient_json.hpp"
#include "cli/report_pdf.hpp"
#include "cli/terminal_text.hpp"
#include "text/enum_text.hpp"
#include "text/event_text.hpp"
#include "text/joint_text.hpp"
#include "text/local_format.hpp"

namespace ulel::app {
namespace {

QJsonValue orNull(const std::optional<double>& v) { return v ? QJsonValue(*v) : QJsonValue(); }

/// What a report lists of a session's stored events: safety trips (spasms included) and alarms.
using SafetyEvents = std::map<std::int64_t, std::vector<StoredEvent>>;

QJsonArray toJson(const std::vector<database::StoredEvent>& events) {
  QJsonArray a;
  for (const auto& e : events)
    a.append(QJsonObject{{"t_s", e.t_s},
                         {"kind", QString::fromLatin1(session::toString(e.kind))},
                         {"code", e.code.empty() ? QJsonValue() : QJsonValue(QString::fromStdString(e.code))},
                         {"joint", e.joint >= 0 && e.joint < kJoints ? QJsonValue(jointKey(e.joint)) : QJsonValue()},
                         {"value", e.value},
                         {"limit", e.limit},
                         {"text", eventText(e)}});
  return a;
}

template <typename Member>
QJsonArray perJoint(const database::ProgressSessionRow& row, Member member) {
  QJsonArray a;
  for (const auto& j : row.joints) a.append(orNull(j.*member));
  return a;
}

QJsonObject toJson(const database::MetricTrend& t) {
  return QJsonObject{{"sessions_with_value", t.count},
                     {"slope_per_session", orNull(t.slope_per_session)},
                     {"first", orNull(t.first)},
                     {"last", orNull(t.last)},
                     {"change", orNull(t.change)}};
}

QJsonObject toJson(const database::ProgressReport& r, const SafetyEvents& events) {
  QJsonArray sessions;
  for (const auto& s : r.sessions) {
    QJsonObject o;
    o["id"] = static_cast<double>(s.session_id);
    o["date"] = QString::fromStdString(s.date);
    o["protocol"] = QString::fromStdString(s.protocol_id);
    o["protocol_name"] = QString::fromStdString(s.protocol_name);
    o["duration_s"] = orNull(s.duration_s);
    o["status"] = QString::fromLatin1(session::toString(s.status));
    o["therapist"] = s.therapist ? QJsonValue(QString::fromStdString(*s.therapist)) : QJsonValue();
    o["rte_percent"] = perJoint(s, &database::JointResult::rte_percent);
    o["mcv_Nm"] = perJoint(s, &database::JointResult::mcv_Nm);
    o["tau_h_rms_Nm"] = perJoint(s, &database::JointResult::tau_h_rms_Nm);
    o["tau_h_peak_Nm"] = perJoint(s, &database::JointResult::tau_h_peak_Nm);
    o["stiffness_Nm_per_rad"] = perJoint(s, &database::JointResult::stiffness_Nm_per_rad);
    o["viscosity_Nms_per_rad"] = perJoint(s, &database::JointResult::viscosity_Nms_per_rad);
    QJsonArray notes;
    for (const auto& jr : s.joints)
      notes.append(jr.passive_fit_note ? QJsonValue(QString::fromStdString(*jr.passive_fit_note)) : QJsonValue());
    o["passive_fit_note"] = notes;
    o["samples"] = static_cast<double>(s.samples);
    o["safety_events"] = toJson(events.at(s.session_id));
    o["note"] =
        s.note ? QJsonValue(QJsonObject{
                     {"text", QString::fromStdString(s.note->text)},
                     {"written_at", QString::fromStdString(s.note->written_at)},
                     {"author", s.note->author ? QJsonValue(QString::fromStdString(*s.note->author)) : QJsonValue()}})
               : QJsonValue();
    sessions.append(o);
  }
  QJsonObject trend;
  for (int j = 0; j < kJoints; ++j) {
    const auto& t = r.trend[static_cast<size_t>(j)];
    trend[jointKey(j)] = QJsonObject{{"rte_percent", toJson(t.rte_percent)},
                                     {"stiffness_Nm_per_rad", toJson(t.stiffness_Nm_per_rad)},
                                     {"viscosity_Nms_per_rad", toJson(t.viscosity_Nms_per_rad)}};
  }
  return QJsonObject{{"patient", app::toJson(r.patient)}, {"sessions", sessions}, {"trend", trend}};
}

QString cell(const std::optional<double>& v, int width, int precision) {
  return v ? QStringLiteral("%L1").arg(*v, width, 'f', precision)
           : QStringLiteral("%1").arg(QStringLiteral("—"), width);
}

QString toText(const database::ProgressReport& r, const SafetyEvents& events) {
  const auto& p = r.patient.data;
  QString t = Cli::tr("Progress report — %1 (%2), %n session(s)\n", nullptr, static_cast<int>(r.sessions.size()))
                  .arg(escapeForTerminal(p.name), escapeForTerminal(p.identifier));
  for (const auto& s : r.sessions) {
    t += Cli::tr("\nsession %1  %2  %3  %4 s  %5  (%6 samples)  run by %7\n")
             .arg(s.session_id)
             .arg(QLocale().language() == QLocale::C ? QString::fromStdString(s.date.substr(0, 16))
                                                     : localDateTime(s.date),
                  escapeForTerminal(s.protocol_name))
             .arg(s.duration_s ? QLocale().toString(*s.duration_s, 'f', 1) : QStringLiteral("—"))
             .arg(sessionStatusText(s.status))
             .arg(s.samples)
             .arg(s.therapist ? QString::fromStdString(*s.therapist) : QStringLiteral("—"));
    t += QStringLiteral("  %1 %2 %3 %4 %5 %6 %7\n")
             .arg(Cli::tr("joint"), -9)
             .arg(QStringLiteral("RTE %"), 8)
             .arg(QStringLiteral("MCV N·m"), 9)
             .arg(QStringLiteral("τh peak N·m"), 12)
             .arg(QStringLiteral("τh RMS N·m"), 11)
             .arg(QStringLiteral("k N·m/rad"), 10)
             .arg(QStringLiteral("b N·m·s/rad"), 12);
    for (int j = 0; j < kJoints; ++j) {
      const auto& jr = s.joints[static_cast<size_t>(j)];
      t += QStringLiteral("  %1 %2 %3 %4 %5 %6 %7\n")
               .arg(jointKey(j), -9)
               .arg(cell(jr.rte_percent, 8, 3), cell(jr.mcv_Nm, 9, 2), cell(jr.tau_h_peak_Nm, 12, 3),
                    cell(jr.tau_h_rms_Nm, 11, 3), cell(jr.stiffness_Nm_per_rad, 10, 3),
                    cell(jr.viscosity_Nms_per_rad, 12, 4));
    }
    for (int j = 0; j < kJoints; ++j) {
      const auto& note = s.joints[static_cast<size_t>(j)].passive_fit_note;
      if (note) t += Cli::tr("  %1 k, b withheld: %2\n").arg(jointKey(j), QString::fromStdString(*note));
    }
    // Stored safety events, in the reader's language (their codes and parameters; angles in degrees).
    for (const auto& e : events.at(s.session_id))
      t += QStringLiteral("  t = %1 s: %2\n").arg(e.t_s, 0, 'f', 3).arg(escapeForTerminal(eventText(e)));
    if (s.note) {  // the therapist's note, each of its lines escaped, the later ones indented
      QStringList lines;
      for (const QString& line : QString::fromStdString(s.note->text).split(QLatin1Char('\n')))
        lines << escapeForTerminal(line);
      t += Cli::tr("  note by %1: %2\n")
               .arg(s.note->author ? QString::fromStdString(*s.note->author) : QStringLiteral("—"),
                    lines.join(QStringLiteral("\n    ")));
    }
  }
  t += Cli::tr("\nTrend across sessions (least-squares slope per session; first → last):\n");
  for (int j = 0; j < kJoints; ++j) {
    const auto& tr = r.trend[static_cast<size_t>(j)];
    auto line = [](const char* what, const database::MetricTrend& m, int precision) {
      if (m.count == 0) return QStringLiteral("%1 —").arg(QString::fromUtf8(what));
      return Cli::tr("%1 %2 → %3 (slope %4)")
          .arg(QString::fromUtf8(what))
          .arg(
              QLocale().toString(*m.first, 'f', precision), QLocale().toString(*m.last, 'f', precision),
              m.slope_per_session ? QLocale().toString(*m.slope_per_session, 'f', precision + 1) : QStringLiteral("—"));
    };
    t += QStringLiteral("  %1 %2; %3; %4\n")
             .arg(jointKey(j), -9)
             .arg(line("RTE %", tr.rte_percent, 3), line("k N·m/rad", tr.stiffness_Nm_per_rad, 3),
                  line("b N·m·s/rad", tr.viscosity_Nms_per_rad, 4));
  }
  return t;
}
}  // namespace

int runReportCommand(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription(Cli::tr(
      "A patient's progress: per session the date, protocol, duration, status, RTE and MCV, interaction-torque\n"
      "peak and RMS, passive stiffness and viscosity per joint, its safety events (trips, spasms, alarms) in the\n"
      "reader's language; and the trend across sessions."));
  p.addHelpOption();
  addDatabaseOption(p);
  p.addOption({"patient", Cli::tr("Patient identifier."), "ID"});
  p.addOption({"json", Cli::tr("Print JSON: {\"patient\": {...}, \"sessions\": [...], \"trend\": {...}}.")});
  p.addOption({"pdf", Cli::tr("Write the PDF report (the GUI's export) to FILE instead of printing."), "FILE"});
  addLoginOptions(p);
  parseArguments(p, QStringList{"ulel report"} + args);
  if (!p.isSet("patient"))
    throw UsageError(QT_TRANSLATE_NOOP("ulel::cli", "--%1 is required"), {QStringLiteral("patient")});
  if (p.isSet("pdf")) checkReportPdfTarget(p.value("pdf"));
  auto services = openServices(p, DatabaseAccess::Read);
  const Actor actor = authenticate(p, *services);
  ReportService& reports = services->reports();
  report::ReportData data;
  try {
    data = reports.reportData(actor, reports.patientByIdentifier(actor, p.value("patient")).id);
  } catch (const NotFoundError& e) {
    throw UsageError(e);
  }
  const ProgressReport& report = data.progress;
  if (p.isSet("pdf")) writeReportPdf(data, actor, p.value("pdf"));
  reports.recordExport(actor, "patient:" + report.patient.data.identifier,
                       std::string(p.isSet("pdf")    ? "PDF"
                                   : p.isSet("json") ? "JSON"
                                                     : "text") +
                           ", " + std::to_string(report.sessions.size()) + " session(s)");
  if (p.isSet("pdf")) return reportPdfWritten(report, p.value("pdf"));
  const SafetyEvents& events = data.safety_events;
  printOut(p.isSet("json") ? QString::fromUtf8(QJsonDocument(toJson(report, events)).toJson(QJsonDocument::Indented))
                           : toText(report, events));
  return 0;
}

}  // namespace ulel::app
