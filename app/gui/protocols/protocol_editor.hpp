#pragma once
// The protocol editor: one input for every field of the protocol format (protocols/README.md):
// identifier, name, notes, mode, sequential order, per joint whether it moves, its turning points
// and its pace (period or peak speed), repetitions, sets, rest between sets, the progressive
// range, controller, observer, rest pose, and the ramp-in and ramp-out limits. Degrees (°, °/s,
// °/s²) in the UI, SI in the prescription it makes.
//
// It holds no rule: showIssues() puts each validation issue (protocols::validate, the checks the
// CLI makes) next to the field it names, in the CLI's words (errorText), marks the input, and
// lists the issues of no single field at the top. Each marked field shows an icon and text, not
// colour alone.
#include <QWidget>
#include <array>
#include <map>
#include <string>
#include <vector>

#include "ulel/protocols/prescription.hpp"
#include "ulel/protocols/validation.hpp"

class QCheckBox;
class QComboBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QSpinBox;

namespace ulel::app {

class SiSpinBox;

class ProtocolEditor : public QWidget {
  Q_OBJECT
 public:
  explicit ProtocolEditor(QWidget* parent = nullptr);

  /// Shows `p` in every input (changed() is emitted once).
  void setPrescription(const protocols::Prescription& p);
  /// The prescription the inputs describe now.
  [[nodiscard]] protocols::Prescription prescription() const;
  /// Stored protocols are never changed (sessions refer to them): they are shown read-only.
  void setEditable(bool editable);
  [[nodiscard]] bool isEditable() const noexcept { return editable_; }

  /// `refusals`: issues that refuse the protocol (device); `warnings`: further issues against the
  /// selected patient's prescribed range. Clears every field's previous mark.
  void showIssues(const std::vector<protocols::ValidationIssue>& refusals,
                  const std::vector<protocols::ValidationIssue>& warnings);
  /// The message shown next to `field` (a validation field name, e.g. "joints.elbow.max_rad"),
  /// empty if none.
  [[nodiscard]] QString issueText(const std::string& field) const;
  /// The input of `field` (tests, the tour), nullptr if the editor has none.
  [[nodiscard]] QWidget* input(const std::string& field) const;

  void retranslate();

 Q_SIGNALS:
  /// Any input changed (not emitted while setPrescription() fills them).
  void changed();

 private:
  struct Field {
    QWidget* input = nullptr;
    QLabel* message = nullptr;
  };
  struct JointInputs {
    QGroupBox* box = nullptr;  ///< checkable: checked = the joint moves
    SiSpinBox* min = nullptr;
    SiSpinBox* max = nullptr;
    QComboBox* pace = nullptr;  ///< period / peak speed
    SiSpinBox* period = nullptr;
    SiSpinBox* peak = nullptr;
  };
  struct RampInputs {
    QGroupBox* box = nullptr;
    SiSpinBox* min_duration = nullptr;
    SiSpinBox* max_speed = nullptr;
    SiSpinBox* max_accel = nullptr;
  };

  QLabel* label(const char* source);
  /// A wrapped line under a section's title that says what the section is for.
  QLabel* hint(const char* source);
  /// The input in a box with its message line below it; registers `fields` on both.
  QWidget* withMessage(QWidget* input, const std::vector<std::string>& fields);
  QWidget* buildGeneral();
  QWidget* buildJoint(int joint);
  QWidget* buildSets();
  QWidget* buildPose();
  QWidget* buildRamp(RampInputs& r, const std::string& name);
  void refillOrder(const std::vector<protocols::Joint>& keep);
  void updateEnabled();
  void emitChanged();
  void connectChanges(QWidget* w);

  bool editable_ = true;
  bool filling_ = false;
  QLabel* general_issues_ = nullptr;
  QLineEdit* id_ = nullptr;
  QLineEdit* name_ = nullptr;
  QPlainTextEdit* notes_ = nullptr;
  QComboBox* mode_ = nullptr;
  QComboBox* order_ = nullptr;
  QComboBox* controller_ = nullptr;
  QComboBox* observer_ = nullptr;
  std::array<JointInputs, kJoints> joints_{};
  QSpinBox* repetitions_ = nullptr;
  QSpinBox* sets_ = nullptr;
  SiSpinBox* rest_ = nullptr;
  QGroupBox* progressive_ = nullptr;
  SiSpinBox* start_fraction_ = nullptr;
  QSpinBox* cycles_ = nullptr;
  std::array<SiSpinBox*, kJoints> rest_pose_{};
  RampInputs ramp_in_;
  RampInputs ramp_out_;
  std::vector<Field> field_uis_;
  std::map<std::string, size_t> fields_;                 ///< validation field name -> field_uis_ index
  std::vector<std::pair<QLabel*, const char*>> labels_;  ///< retranslated
  std::vector<QGroupBox*> sections_;
};

}  // namespace ulel::app
