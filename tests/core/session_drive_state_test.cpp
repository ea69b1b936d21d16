// Per-joint drive state and the quick stop at the engine's seam (robot_backend.hpp): a drive fault's
// error code goes into the safety trip (value and message), and an emergency stop or a safe stop
// quick-stops the drives before the brakes engage, while a normal stop or completion never does.
// Lockstep, faults injected at the fake backend mid-exercise.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <type_traits>

#include "session_rig.hpp"

namespace ulel::session::testing {
namespace {

TEST(SessionDriveState, ADriveFaultTripNamesTheJointTheErrorCodeAndTheCia402State) {
  SessionRig rig(false);
  ASSERT_TRUE(rig.runUntil(3.0));
  rig.backend.drive_fault_code = 0x2310;  // CiA 402: continuous over-current
  rig.backend.drive_fault_joint = 1;
  rig.runUntil(3.1);
  EXPECT_EQ(rig.runToEnd().status, SessionStatus::Faulted);
  const SessionEvent* trip = nullptr;
  for (const auto& e : rig.sink.events)
    if (e.kind == EventKind::SafetyTrip && e.code == EventCode::BackendHealth && trip == nullptr) trip = &e;
  ASSERT_NE(trip, nullptr);
  EXPECT_EQ(trip->joint, 1);
  EXPECT_DOUBLE_EQ(trip->value, static_cast<double>(0x2310));
  const std::string message(trip->message.data());
  EXPECT_NE(message.find("drive fault 0x2310"), std::string::npos) << message;
  EXPECT_NE(message.find("fault)"), std::string::npos) << message;  // the CiA 402 state
}

TEST(SessionDriveState, ADriveFaultTripQuickStopsTheDrivesBeforeTheBrakes) {
  SessionRig rig(false);
  ASSERT_TRUE(rig.runUntil(3.0));
  const long writes_before = rig.backend.writes();
  rig.backend.drive_fault_joint = 0;
  rig.runUntil(3.1);
  rig.runToEnd();
  EXPECT_EQ(rig.backend.quick_stops, 1);  // once, not every cycle
  // In the cycle of the trip, before that cycle's write() (which carries the brakes).
  EXPECT_EQ(rig.backend.quick_stop_at, writes_before);
}

TEST(SessionDriveState, AnEmergencyStopQuickStopsTheDrives) {
  SessionRig rig(false);
  ASSERT_TRUE(rig.runUntil(3.0));
  ASSERT_EQ(rig.engine->request(SessionCommand::EmergencyStop), CommandRefusal::None);
  rig.runUntil(3.1);
  EXPECT_EQ(rig.runToEnd().status, SessionStatus::Stopped);
  EXPECT_EQ(rig.backend.quick_stops, 1);
  EXPECT_TRUE(brakesEngaged(rig.backend.lastCommand()));
}

TEST(SessionDriveState, ACompletedOrStoppedSessionNeverQuickStops) {
  {
    SessionRig rig(false);
    EXPECT_EQ(rig.runToEnd().status, SessionStatus::Completed);
    EXPECT_EQ(rig.backend.quick_stops, 0);
  }
  {
    SessionRig rig(false);
    ASSERT_TRUE(rig.runUntil(3.0));
    ASSERT_EQ(rig.engine->request(SessionCommand::Stop), CommandRefusal::None);
    EXPECT_EQ(rig.runToEnd().status, SessionStatus::Stopped);
    EXPECT_EQ(rig.backend.quick_stops, 0);
  }
}

TEST(SessionDriveState, JointHealthStaysTriviallyCopyableForTheRtPath) {
  static_assert(std::is_trivially_copyable_v<JointHealth>);
  JointHealth h;
  EXPECT_EQ(h.drive_state, DriveState::Unknown);
  EXPECT_EQ(h.fault_code, 0);
  EXPECT_STREQ(toString(DriveState::QuickStopActive), "quick stop active");
  EXPECT_STREQ(toString(DriveState::Fault), "fault");
}

}  // namespace
}  // namespace ulel::session::testing
