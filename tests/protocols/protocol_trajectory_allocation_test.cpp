// sample() and phaseAt() run in the 1 kHz path: they must not touch the heap.
// This file replaces the global operator new/delete of the test binary with
// counting versions, which catches every heap allocation (not only Eigen's).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <utility>
#include <vector>

#include "test_prescriptions.hpp"
#include "ulel/protocols/trajectory.hpp"

namespace {
std::atomic<long> g_heap_allocations{0};

void* countedAlloc(std::size_t n) {
  g_heap_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t n) { return countedAlloc(n); }
void* operator new[](std::size_t n) { return countedAlloc(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace ulel::protocols {
namespace {

TEST(ProtocolTrajectoryRt, SampleAndPhaseDoNotAllocate) {
  Prescription p = test::sequentialAll();
  p.progressive = ProgressiveRange{0.5, 2};
  const ProtocolTrajectory traj(p, Vec3(0.1, 0.6, -0.2), model::defaultDeviceConfig());
  // The counter itself works: constructing a vector allocates.
  const long before_check = g_heap_allocations.load();
  { const std::vector<double> v(16, 1.0); }
  ASSERT_GT(g_heap_allocations.load(), before_check);

  double checksum = 0.0;
  const long before = g_heap_allocations.load();
  Eigen::internal::set_is_malloc_allowed(false);
  for (double t = -1.0; t < traj.duration() + 1.0; t += 1e-3) {
    const auto s = traj.sample(t);
    checksum += s.q_rad.sum() + s.dq_radps.sum() + s.ddq_radps2.sum();
    checksum += static_cast<double>(traj.phaseAt(t).phase);
  }
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(g_heap_allocations.load(), before);
  EXPECT_TRUE(std::isfinite(checksum));
}

// RT-safe entry points are noexcept (checked at compile time).
static_assert(noexcept(std::declval<const ProtocolTrajectory&>().sample(0.0)));
static_assert(noexcept(std::declval<const ProtocolTrajectory&>().phaseAt(0.0)));
static_assert(noexcept(std::declval<const ProtocolTrajectory&>().duration()));

}  // namespace
}  // namespace ulel::protocols
