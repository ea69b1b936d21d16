#include "gui/protocols/protocols_page.hpp"

#include <QLabel>
#include <QListWidget>
#include <QLocale>

#include "text/joint_text.hpp"
#include "ulel/angles.hpp"

namespace ulel::app {

void ProtocolsPage::assign() {
  if (!station().actor() || !station().currentPatient() || draft_ != Draft::Stored) return;
  try {
    service_.assign(*station().actor(), *station().currentPatient(), draft_id_.toStdString());
    showStatus(true,
               tr("Assigned %1 to patient %2.")
                   .arg(draft_id_, patient_row_ ? QString::fromStdString(patient_row_->data.identifier) : QString()));
  } catch (const std::exception& e) {
    showStatus(false, tr("Not assigned: %1").arg(describe(e)));
  }
  refreshPatient();
}

void ProtocolsPage::unassign() {
  QListWidgetItem* item = assigned_->currentItem();
  if (!station().actor() || !station().currentPatient() || item == nullptr) return;
  const QString id = item->data(Qt::UserRole).toString();
  try {
    service_.unassign(*station().actor(), *station().currentPatient(), id.toStdString());
    showStatus(true, tr("Protocol %1 is no longer assigned.").arg(id));
  } catch (const std::exception& e) {
    showStatus(false, describe(e));
  }
  refreshPatient();
}

void ProtocolsPage::refreshPatient() {
  patient_row_.reset();
  patient_range_ = {};
  assigned_->clear();
  const auto id = station().currentPatient();
  if (!id || !station().actor()) {
    patient_->setText(tr("No patient chosen (patients screen): protocols are checked against the device only."));
  } else {
    try {
      patient_row_ = service_.patient(*station().actor(), *id);
      patient_range_ = patientRangeOf(*patient_row_);
      QStringList ranges;
      const QLocale l;
      for (int j = 0; j < kJoints; ++j)
        if (const auto& r = patient_row_->data.prescribed_range[static_cast<size_t>(j)])
          ranges << tr("%1 %2° to %3°")
                        .arg(jointLabel(j), l.toString(radToDeg(r->min_rad), 'f', 1),
                             l.toString(radToDeg(r->max_rad), 'f', 1));
      patient_->setText(tr("%1 (%2). Prescribed range: %3.")
                            .arg(QString::fromStdString(patient_row_->data.name),
                                 QString::fromStdString(patient_row_->data.identifier),
                                 ranges.isEmpty() ? tr("none (device limits)") : ranges.join(QStringLiteral(", "))));
      for (const auto& a : service_.assigned(*station().actor(), *id)) {
        auto* item = new QListWidgetItem(QStringLiteral("%1 — %2").arg(QString::fromStdString(a.protocol_id),
                                                                       QString::fromStdString(a.protocol_name)),
                                         assigned_);
        item->setData(Qt::UserRole, QString::fromStdString(a.protocol_id));
      }
    } catch (const std::exception& e) {
      patient_row_.reset();
      patient_->setText(describe(e));
    }
  }
  revalidate();
  refreshActions();
}

}  // namespace ulel::app
