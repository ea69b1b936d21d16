#include "ulel/session/realtime_thread.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <algorithm>
#include <cerrno>

namespace ulel::session {

int requestFifoScheduling(int priority) noexcept {
  sched_param sp{};
  sp.sched_priority = priority;
  return pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
}

LockedRegion stackTop(std::size_t bytes) noexcept {
  void* stack_addr = nullptr;
  std::size_t stack_size = 0;
  pthread_attr_t attr;
  if (pthread_getattr_np(pthread_self(), &attr) != 0) return {};
  if (pthread_attr_getstack(&attr, &stack_addr, &stack_size) != 0) stack_addr = nullptr;
  pthread_attr_destroy(&attr);
  if (stack_addr == nullptr) return {};
  const std::size_t n = std::min(stack_size, bytes);
  return {static_cast<const unsigned char*>(stack_addr) + (stack_size - n), n};
}

int lockRegion(const LockedRegion& r) noexcept {
  if (r.address == nullptr) return EINVAL;
  return mlock(r.address, r.bytes) == 0 ? 0 : errno;
}

void unlockRegion(LockedRegion& r) noexcept {
  if (r.bytes != 0) (void)munlock(r.address, r.bytes);
  r = LockedRegion{};
}

void prefaultStack() noexcept {
  volatile unsigned char buffer[64 * 1024];
  for (std::size_t i = 0; i < sizeof(buffer); i += 4096) buffer[i] = 0;
}

}  // namespace ulel::session
