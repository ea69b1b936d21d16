#include "session/display_tap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace ulel::app {

std::uint64_t displayStrideFor(double period_s) noexcept {
  if (!(period_s > 0.0)) return 1;
  return static_cast<std::uint64_t>(std::max(1.0, std::round(1.0 / (kDisplayRate_Hz * period_s))));
}

DisplayTap::DisplayTap(session::SessionSink& inner, std::uint64_t cycle_stride)
    : inner_(inner),
      stride_(cycle_stride),
      samples_(std::make_unique<SampleRing>()),
      events_(std::make_unique<EventRing>()) {
  if (cycle_stride == 0) throw std::invalid_argument("DisplayTap: cycle_stride must be at least 1");
}

void DisplayTap::writeSamples(const session::TelemetrySample* samples, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i)
    if (samples[i].cycle % stride_ == 0) (void)samples_->tryPush(samples[i]);  // full: dropped, counted
  inner_.writeSamples(samples, count);
}

void DisplayTap::writeEvent(const session::SessionEvent& event) {
  (void)events_->tryPush(event);
  inner_.writeEvent(event);
}

namespace {
template <typename Ring, typename T>
std::size_t drainRing(Ring& ring, std::mutex& consumer, std::vector<T>& out) {
  std::unique_lock<std::mutex> lock(consumer, std::try_to_lock);
  if (!lock.owns_lock()) return 0;  // another thread is draining: never wait
  std::array<T, 64> batch;
  std::size_t total = 0;
  while (const std::size_t n = ring.popBatch(batch.data(), batch.size())) {
    out.insert(out.end(), batch.begin(), batch.begin() + static_cast<std::ptrdiff_t>(n));
    total += n;
  }
  return total;
}
}  // namespace

std::size_t DisplayTap::drainTelemetry(std::vector<session::TelemetrySample>& out) {
  return drainRing(*samples_, sample_consumer_, out);
}

std::size_t DisplayTap::drainEvents(std::vector<session::SessionEvent>& out) {
  return drainRing(*events_, event_consumer_, out);
}

}  // namespace ulel::app
