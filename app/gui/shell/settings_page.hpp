#pragma once
// Settings: the language (English or French, switched live: Station::setSettings installs the
// translator and every window retranslates), the inactivity before the automatic log-off, the
// rate of the stored time series, and the units (degrees in the UI, always: shown, not a choice).
// Each change applies at once and is kept per user (QSettings).
// The clinic's identity (name and contact line, the header of every progress report) is the
// station's, kept in the database (report/clinic_identity.hpp): everyone sees it, only an admin
// edits and saves it (a refusal or a bad line is said inline, in the CLI's words).
// The station's robot (StationRobot: the simulated arm only, or CANopen drives on a CAN interface
// with a device configuration file and a control period) is an admin's too: checked as a session
// would use it (applyCanBackendChoice: the device file loads, the period fits) before it is kept,
// on a worker thread (the page shows that it is saving, the robot's controls disabled);
// everyone else sees it read-only. The Run-session screen offers it and checks the drives.
#include <QString>
#include <exception>

#include "gui/station_page.hpp"

class QComboBox;
class QFormLayout;
class QGroupBox;
class QHBoxLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace ulel::app {
class StationWorker;
struct StationRobot;
}  // namespace ulel::app

namespace ulel::app {

class SettingsPage : public StationPage {
  Q_OBJECT
 public:
  explicit SettingsPage(Station& station, QWidget* parent = nullptr);
  [[nodiscard]] QString title() const override;
  void retranslate() override;
  void activated() override {
    load();
    loadClinic();
    loadRobot();
  }
  /// The page, then its robot box as an admin fills it in for CANopen drives (not saved).
  void tour(TourCamera& camera) override;

 private:
  /// The controls from the station's settings (signals blocked).
  void load();
  void apply();
  /// The clinic's fields from the database; editable for an admin only.
  void loadClinic();
  void saveClinic();
  [[nodiscard]] bool mayEditClinic() const;
  /// The station's robot from the settings; editable for an admin only, never during a session.
  void loadRobot();
  /// Reads the device file and writes its approval on robot_worker_; the controls are disabled meanwhile.
  void saveRobot();
  /// Keeps `robot` in the station's settings and says so.
  void robotSaved(const StationRobot& robot);
  [[nodiscard]] static QString robotSaveError(const std::exception_ptr& error);
  void showRobotFields();
  [[nodiscard]] bool mayEditRobot() const;

  /// A box's Save button and the status line beside it (`error`: the line says why a save failed).
  struct SaveRow {
    QPushButton* button = nullptr;
    QLabel* status = nullptr;
    bool error = false;
  };
  /// Makes `row`'s button and status line in `box`, named `button_name` and `status_name`, and
  /// returns their layout (the button, then the line taking the rest of the width).
  static QHBoxLayout* makeSaveRow(SaveRow& row, QWidget* box, const QString& button_name, const QString& status_name);

  QLabel* heading_ = nullptr;
  QFormLayout* form_ = nullptr;  ///< language, log-off, rate, units
  QComboBox* language_ = nullptr;
  QSpinBox* logoff_ = nullptr;
  QComboBox* rate_ = nullptr;
  QLabel* units_ = nullptr;
  QLabel* note_ = nullptr;
  QGroupBox* clinic_box_ = nullptr;
  QFormLayout* clinic_form_ = nullptr;
  QLineEdit* clinic_name_ = nullptr;
  QLineEdit* clinic_contact_ = nullptr;
  SaveRow clinic_save_;
  QGroupBox* robot_box_ = nullptr;
  QComboBox* robot_kind_ = nullptr;
  QLineEdit* robot_interface_ = nullptr;
  QLineEdit* robot_device_ = nullptr;
  QComboBox* robot_period_ = nullptr;
  SaveRow robot_save_;
  QFormLayout* robot_form_ = nullptr;
  StationWorker* robot_worker_ = nullptr;
};

}  // namespace ulel::app
