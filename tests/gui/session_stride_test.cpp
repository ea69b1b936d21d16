// The display's "missed samples" at a control period other than 1 ms: the page counts gaps in the display
// samples' cycles with the decimation the service's display tap uses (SessionService::displayStride()), not
// one computed from 1 kHz. At 2 ms the tap keeps every 5th cycle (100 Hz of session time): drained at the
// page's pace, every sample is shown and none is counted missed.
#include <QLabel>
#include <QPushButton>
#include <QTest>

#include "gui/session/live_plot.hpp"
#include "session_robot_fixture.hpp"

namespace ulel::app::testing {
namespace {

class SessionStrideTest : public SessionRobotFixture {};

TEST_F(SessionStrideTest, AtTwoMillisecondsTheDisplayUsesTheServicesStrideAndMissesNothing) {
  ASSERT_NO_FATAL_FAILURE(makeDrives());
  ASSERT_NO_FATAL_FAILURE(choose(patient_id_, QStringLiteral("long")));
  ASSERT_NO_FATAL_FAILURE(chooseRobot(2));
  ASSERT_NO_FATAL_FAILURE(startSession());
  SessionService* const service = page_->service();
  EXPECT_EQ(service->displayStride(), 5u);  // 100 Hz of session time at 2 ms
  auto* timing = find<QLabel>(QStringLiteral("timingStatistics"));

  // Drained every frame: every display sample shown, none missed; consecutive samples are one stride apart.
  ASSERT_TRUE(waitFor([this] { return page_->service() == nullptr || page_->plot()->samplesShown() >= 500; }, 120000));
  ASSERT_EQ(page_->service(), service) << "the session ended early";
  EXPECT_EQ(service->droppedDisplaySamples(), 0u);
  EXPECT_EQ(page_->plot()->missedSamples(), 0u);
  EXPECT_TRUE(timing->text().contains(QStringLiteral(" 0 missed"))) << timing->text().toStdString();

  QTest::mouseClick(button("sessionEmergencyStop"), Qt::LeftButton);
  ASSERT_TRUE(waitForOutcome());
  EXPECT_EQ(page_->plot()->missedSamples(), 0u);
}

}  // namespace
}  // namespace ulel::app::testing
