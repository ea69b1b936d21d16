// The display's "missed samples" at a control period other than 1 ms: the page counts gaps in the display
// samples' cycles with the decimation the service's display tap uses (SessionService::displayStride()), not
// one computed from 1 kHz. At 2 ms the tap keeps every 5th cycle (100 Hz of session time): drained at the
// page's pace, every sample is shown and none is counted missed.
#include <QLabel>
#include <QPushButton>
#include <QTest>

#include <vector>

#include "gui/session/live_plot.hpp"
#include "session/display_tap.hpp"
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

/// Takes everything and keeps nothing: the storage behind the display tap.
class NullSink final : public session::SessionSink {
 public:
  void writeSamples(const session::TelemetrySample*, std::size_t) override {}
  void writeEvent(const session::SessionEvent&) override {}
  void commit() override {}
  void finish(const session::SessionSummary&) override {}
};

/// Feeds `cycles` consecutive control cycles from first_cycle to the tap, as the recorder does.
void feed(DisplayTap& tap, std::uint64_t first_cycle, std::uint64_t cycles, double period_s) {
  std::vector<session::TelemetrySample> batch(1);
  for (std::uint64_t c = first_cycle; c < first_cycle + cycles; ++c) {
    batch[0].cycle = c;
    batch[0].t_s = static_cast<double>(c) * period_s;
    tap.writeSamples(batch.data(), batch.size());
  }
}

// The display path at a 10 ms period, as the session service builds it (displayStrideFor) and as the page
// counts (LivePlot::append with the service's stride): drained in time, nothing is counted missed; when
// the page stops draining and the ring fills, exactly the samples the ring dropped are counted missed
// (with the 1 kHz stride of 10 the page counted a tenth of them).
TEST(SessionDisplayStride, AtTenMillisecondsTheMissedCountIsExactlyWhatAFullRingDropped) {
  constexpr double kPeriod_s = 0.010;
  EXPECT_EQ(displayStrideFor(0.001), 10u);
  EXPECT_EQ(displayStrideFor(0.002), 5u);
  EXPECT_EQ(displayStrideFor(0.005), 2u);
  ASSERT_EQ(displayStrideFor(kPeriod_s), 1u);
  NullSink storage;
  DisplayTap tap(storage, displayStrideFor(kPeriod_s));
  LivePlot plot;
  std::vector<session::TelemetrySample> drained;
  std::uint64_t cycle = 0;

  // Drained every 100 cycles (1 s of session time): nothing dropped, nothing missed.
  for (int frame = 0; frame < 20; ++frame, cycle += 100) {
    feed(tap, cycle, 100, kPeriod_s);
    drained.clear();
    ASSERT_EQ(tap.drainTelemetry(drained), 100u);
    plot.append(drained.data(), drained.size(), tap.cycleStride());
  }
  EXPECT_EQ(tap.droppedSamples(), 0u);
  EXPECT_EQ(plot.missedSamples(), 0u);
  EXPECT_EQ(plot.samplesShown(), 2000u);

  // The page stalls for 60 s of session time: the ring (40 s at 100 Hz) fills and drops the rest.
  feed(tap, cycle, 6000, kPeriod_s);
  cycle += 6000;
  const std::uint64_t dropped = tap.droppedSamples();
  ASSERT_GT(dropped, 1000u);
  drained.clear();
  (void)tap.drainTelemetry(drained);
  plot.append(drained.data(), drained.size(), tap.cycleStride());
  // The next frame's samples come after the gap the dropped ones left.
  feed(tap, cycle, 100, kPeriod_s);
  drained.clear();
  ASSERT_EQ(tap.drainTelemetry(drained), 100u);
  plot.append(drained.data(), drained.size(), tap.cycleStride());
  EXPECT_EQ(plot.missedSamples(), dropped);
  EXPECT_EQ(plot.samplesShown() + plot.missedSamples(), 2000u + 6000u + 100u);
}

}  // namespace
}  // namespace ulel::app::testing
