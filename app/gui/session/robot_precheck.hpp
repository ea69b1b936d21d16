#pragma once
// The real robot in the session screen's pre-check: the station's robot setting as the request's
// backend, and the robot check (session/robot_check.hpp, the rules of `ulel hardware check`) as
// pre-check rows: one for the bus and the drives together (the "Robot" row), one per drive with its
// node, identity, NMT and CiA 402 state, limit switches, fault and referencing.
//
// The check itself blocks (SDO reads with bounded timeouts): the page runs checkCanRobot() on a worker
// thread (QtConcurrent) and shows these rows "checking" with a busy indicator until it answers.
#include <QString>
#include <vector>

#include "gui/session/session_precheck.hpp"
#include "gui/station.hpp"
#include "session/can_backend_choice.hpp"
#include "session/robot_check.hpp"

namespace ulel::app {

/// The station's robot as the front ends' common choice (no sync-clock drives: those are the tests').
[[nodiscard]] CanBackendChoice robotChoice(const StationRobot& robot);

/// One line that names the station's robot ("CANopen drives on can0 · device file … · period …").
[[nodiscard]] QString robotDescription(const StationRobot& robot);

/// The "Robot" row for a finished check: passed when the bus opened, the cyclic exchange fits the bus
/// and every drive passes; else why not, and what to do.
[[nodiscard]] PreCheckItem robotItem(const RobotCheckReport& report);
/// The rows of the three drives (shoulder, elbow, wrist); empty when the bus did not open.
[[nodiscard]] std::vector<PreCheckRow> driveRows(const RobotCheckReport& report);
/// The "Referencing" row (incremental encoders, session/robot_check.hpp): passed when every drive found is
/// referenced, or when the therapist confirmed the reference pose (the drives are then referenced at Start,
/// reference_pose_rad shown in degrees); else failed, with what to do.
[[nodiscard]] PreCheckItem referenceItem(const RobotCheckReport& report, bool pose_confirmed,
                                         const Vec3& reference_pose_rad);
/// The rows while the check runs.
[[nodiscard]] std::vector<PreCheckRow> pendingDriveRows();

}  // namespace ulel::app
