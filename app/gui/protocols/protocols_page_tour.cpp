#include "gui/protocols/protocols_page.hpp"

// The screenshot tour of the protocols screen (`ulel gui --tour DIR`, the tests' tours).
#include "gui/protocols/protocol_editor.hpp"
#include "gui/protocols/protocol_list_model.hpp"
#include "gui/protocols/si_spin_box.hpp"

namespace ulel::app {

void ProtocolsPage::tour(TourCamera& camera) {
  activated();
  selectRow(0);
  camera.shoot(QStringLiteral("protocols"));
  // A new protocol from the elbow template with the elbow's maximum beyond the device's limit:
  // the field is marked with the CLI's message and the preview shows what was asked.
  int elbow = -1;
  for (int r = 0; r < model_->rowCount(); ++r)
    if (model_->entry(r).kind == ProtocolListModel::Kind::Template &&
        model_->entry(r).id == QLatin1String("elbow-gentle-cpm"))
      elbow = r;
  if (elbow < 0) return;
  selectRow(elbow);
  startNew(model_->templateAt(elbow)->prescription, false);
  if (auto* max = qobject_cast<SiSpinBox*>(editor_->input("joints.elbow.max_rad"))) max->setValue(120.0);
  camera.shoot(QStringLiteral("protocols-editor"));
  discardDraft();  // a look, not work: the tour goes on to the next screen
}

}  // namespace ulel::app
