#include "gui/session/session_page.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QListWidget>
#include <QLocale>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QTime>

#include "session/session_choices.hpp"
#include "session/session_notes.hpp"
#include "text/enum_text.hpp"
#include "text/error_text.hpp"
#include "text/event_text.hpp"

namespace ulel::app {

void SessionPage::showOutcome() {
  const SessionOutcome& o = *outcome_;
  QString status, reason;
  switch (o.summary.status) {
    case session::SessionStatus::Completed:
      status = tr("Completed");
      break;
    case session::SessionStatus::Stopped:
      status = tr("Stopped");
      break;
    case session::SessionStatus::Faulted:
      status = tr("Faulted");
      break;
    default:
      status = sessionStatusText(o.summary.status);
  }
  if (o.summary.status != session::SessionStatus::Completed) {
    // Why: the first safety trip, else the operator's stop or emergency stop.
    for (const auto& e : o.events)
      if (e.kind == session::EventKind::SafetyTrip) {
        reason = eventText(e);
        break;
      }
    if (reason.isEmpty())
      for (const auto& e : o.events)
        if (e.code == "command.accepted" && (e.command == "stop" || e.command == "emergency-stop"))
          reason = eventText(e);
  }
  QString text =
      tr("Session %1: %2 after %3 s.").arg(o.session_id).arg(status, QLocale().toString(o.summary.duration_s, 'f', 1));
  if (!reason.isEmpty()) text += QLatin1Char(' ') + tr("Reason: %1").arg(reason);
  outcome_label_->setText(text);
  outcome_box_->setVisible(true);
  auto cell = [](const std::optional<double>& v, int decimals) {
    auto* item = new QTableWidgetItem(v ? QLocale().toString(*v, 'f', decimals) : QStringLiteral("—"));
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
  };
  if (note_->property("session").toLongLong() != o.session_id) {  // a new outcome: its stored note, if any
    note_->setProperty("session", QVariant::fromValue<qlonglong>(o.session_id));
    note_->setPlainText(o.record.note ? QString::fromStdString(o.record.note->text) : QString());
    note_status_->clear();
  }
  for (int j = 0; j < kJoints; ++j) {
    const auto& r = o.record.joints[static_cast<std::size_t>(j)];
    outcome_table_->setItem(j, 0, cell(r.rte_percent, 2));
    outcome_table_->setItem(j, 1, cell(r.mcv_Nm, 2));
    outcome_table_->setItem(j, 2, cell(r.tau_h_rms_Nm, 3));
    outcome_table_->setItem(j, 3, cell(r.tau_h_peak_Nm, 3));
  }
}

void SessionPage::saveNote() {
  if (!outcome_ || !station().actor()) return;
  try {
    (void)writeSessionNote(station().access(), station().database(), *station().actor(), outcome_->session_id,
                           note_->toPlainText().toStdString());
    outcome_->record = storedSession(station().database(), *station().actor(), outcome_->session_id);
    note_status_->setText(tr("Saved at %1.").arg(QLocale().toString(QTime::currentTime(), QLocale::ShortFormat)));
  } catch (const AccessError& e) {
    note_status_->setText(e.text());
  } catch (const DatabaseError& e) {
    note_status_->setText(errorText(e));
  }
}

}  // namespace ulel::app
