#include "gui/review/review_page.hpp"

// The shown report's notes (the patient record's and the sessions') and its one-line summary.
#include <QLabel>
#include <QPlainTextEdit>
#include <QStringList>

#include "report/report_text.hpp"

namespace ulel::app {

void ReviewPage::showNotes() {
  if (!shown_) {
    notes_->clear();
    return;
  }
  // The patient record's notes, then the sessions' notes, newest first (as the PDF has them).
  const auto& progress = shown_->progress;
  QString text = QString::fromStdString(progress.patient.data.notes);
  QStringList sessions;
  for (auto it = progress.sessions.rbegin(); it != progress.sessions.rend(); ++it)
    if (it->note)
      sessions << tr("%1 — %2 (%3):\n%4")
                      .arg(report::formatDateTime(report::parseStoredTime(it->date)),
                           QString::fromStdString(it->protocol_name),
                           it->note->author ? QString::fromStdString(*it->note->author) : QStringLiteral("—"),
                           QString::fromStdString(it->note->text));
  if (!sessions.isEmpty())
    text += (text.isEmpty() ? QString() : QStringLiteral("\n\n")) + tr("Session notes") + QStringLiteral("\n\n") +
            sessions.join(QStringLiteral("\n\n"));
  notes_->setPlainText(text);
}

void ReviewPage::showSummary() {
  if (!shown_) return;
  const auto& p = shown_->progress;
  const QString last =
      p.sessions.empty()
          ? tr("no session yet")
          : tr("last on %1").arg(report::formatDateTime(report::parseStoredTime(p.sessions.back().date)));
  summary_->setText(
      tr("%1 (%2): %n session(s), %3", nullptr, static_cast<int>(p.sessions.size()))
          .arg(QString::fromStdString(p.patient.data.name), QString::fromStdString(p.patient.data.identifier), last));
}

}  // namespace ulel::app
