// The display's "missed samples" at a control period other than 1 ms: the page counts gaps in the display
// samples' cycles with the decimation the service's display tap uses (SessionService::displayStride()), not
// one computed from 1 kHz. At 10 ms the tap keeps every cycle: drained at the page's pace, nothing is missed;
// when the GUI stops draining until the tap's ring is full, the count shown is exactly what the ring dropped.
#include <QLabel>
#include <QPushButton>
#include <QTest>
#include <chrono>
#include <thread>

#include "gui/session/live_plot.hpp"
#include "session_robot_fixture.hpp"

namespace ulel::app::testing {
namespace {

class SessionStrideTest : public SessionRobotFixture {};

TEST_F(SessionStrideTest, AtTenMillisecondsNoSampleIsMissedAndAFullRingsDropsAreCountedExactly) {
  ASSERT_NO_FATAL_FAILURE(makeDrives());
  ASSERT_NO_FATAL_FAILURE(choose(patient_id_, QStringLiteral("long")));
  ASSERT_NO_FATAL_FAILURE(chooseRobot(10));
  ASSERT_NO_FATAL_FAILURE(startSession());
  SessionService* const service = page_->service();
  EXPECT_EQ(service->displayStride(), 1u);  // 100 Hz of session time at 10 ms: every cycle
  auto* timing = find<QLabel>(QStringLiteral("timingStatistics"));

  // Drained every frame: every display sample shown, none missed.
  ASSERT_TRUE(waitFor([this] { return page_->service() == nullptr || page_->plot()->samplesShown() >= 1500; }, 120000));
  ASSERT_EQ(page_->service(), service) << "the session ended early";
  EXPECT_EQ(service->droppedDisplaySamples(), 0u);
  EXPECT_EQ(page_->plot()->missedSamples(), 0u);
  EXPECT_TRUE(timing->text().contains(QStringLiteral(" 0 missed"))) << timing->text().toStdString();

  // The GUI stalls (no event loop, no frame) until the tap's ring has dropped samples; the session goes on.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (service->droppedDisplaySamples() < 300 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_GE(service->droppedDisplaySamples(), 300u);
  ASSERT_EQ(service->state(), ServiceState::Running);
  page_->frame();  // the ring's content; from here on it has room again
  const std::uint64_t dropped = service->droppedDisplaySamples();
  const std::uint64_t shown = page_->plot()->samplesShown();
  ASSERT_TRUE(waitFor([&] { return page_->plot()->samplesShown() > shown + 10; }));  // samples after the gap
  EXPECT_EQ(service->droppedDisplaySamples(), dropped);
  EXPECT_EQ(page_->plot()->missedSamples(), dropped);
  EXPECT_TRUE(timing->text().contains(QStringLiteral(" %1 missed").arg(dropped))) << timing->text().toStdString();

  QTest::mouseClick(button("sessionStop"), Qt::LeftButton);
  ASSERT_TRUE(waitForOutcome());
  EXPECT_EQ(page_->outcome()->summary.status, session::SessionStatus::Stopped);
}

}  // namespace
}  // namespace ulel::app::testing
