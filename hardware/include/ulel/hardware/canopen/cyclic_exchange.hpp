#pragma once
// The master's side of one CiA 402 cyclic-synchronous-torque cycle for up to
// kMaxDrives drives, without I/O (the backend moves the frames):
//
//   t0          SYNC goes out (syncFrame()).
//   t0 + ...    each drive samples at the SYNC and sends TPDO1 (statusword,
//               position actual, torque actual); onFrame() decodes each one,
//               updates that drive's CiA 402 state from its statusword, and
//               keeps the reception time (CLOCK_MONOTONIC from the transport).
//   compute     the controller uses the samples: they describe the plant at the
//               SYNC instant, not at their reception.
//   end         buildRpdos() writes RPDO1 per drive (controlword from the
//               decoded state and the goal, target torque); the drives apply it
//               at the *next* SYNC, so a command acts one period after the
//               sample it was computed from (the one-cycle latency).
//
// A drive that is not in Operation enabled, or that the master is taking out of
// it, gets a target torque of 0 whatever was asked. Every member function is RT-safe (no allocation, lock, I/O, throw).
#include <linux/can.h>

#include <array>
#include <cstdint>

#include "ulel/hardware/canopen/cia402.hpp"
#include "ulel/hardware/canopen/pdo_mapping.hpp"

namespace ulel::hardware::canopen {

inline constexpr int kMaxDrives = 3;

struct DriveSample {
  std::uint16_t statusword = 0;
  std::int32_t position_inc = 0;            ///< 0x6064, encoder increments
  std::int16_t torque_actual_permille = 0;  ///< 0x6077, per mille of 0x6076
  std::int64_t rx_time_ns = 0;              ///< CLOCK_MONOTONIC at reception
  bool fresh = false;                       ///< received since the last beginCycle()
};

class CyclicExchange {
 public:
  /// nodes: the drives' node ids (1..127, distinct); count 1..kMaxDrives. Throws std::invalid_argument. Not RT.
  CyclicExchange(const std::array<std::uint8_t, kMaxDrives>& nodes, int count);

  /// Marks every sample stale; call right after the SYNC went out.
  void beginCycle() noexcept;
  /// Consumes a TPDO1 of one of the drives: true when it was one (decoded or, with a wrong length,
  /// counted in malformed()). Other frames: false.
  bool onFrame(const can_frame& frame, std::int64_t rx_time_ns) noexcept;
  /// True when every drive's TPDO1 arrived in this cycle.
  [[nodiscard]] bool allFresh() const noexcept;

  /// Fills out[0..count-1] with each drive's RPDO1: the controlword towards `goal` decided from the drive's
  /// decoded state (see nextControlword()), and torque_permille, forced to 0 unless the drive is in
  /// Operation enabled and the goal is Operation enabled.
  void buildRpdos(const std::array<std::int16_t, kMaxDrives>& torque_permille, Cia402Goal goal,
                  bool fault_reset_acknowledged, std::array<can_frame, kMaxDrives>& out) noexcept;
  /// The same with one goal per drive (a braked joint is held in Switched on while the others run).
  void buildRpdos(const std::array<std::int16_t, kMaxDrives>& torque_permille,
                  const std::array<Cia402Goal, kMaxDrives>& goals, bool fault_reset_acknowledged,
                  std::array<can_frame, kMaxDrives>& out) noexcept;

  /// Operation-mode-specific controlword bits (4..6, e.g. homing::kControlwordStart) that buildRpdos() adds to
  /// the controlword of a drive in Operation enabled whose goal is Operation enabled; 0 (the default) for none.
  void setModeBits(std::uint16_t bits) noexcept { mode_bits_ = static_cast<std::uint16_t>(bits & 0x0070); }

  [[nodiscard]] const DriveSample& sample(int drive) const noexcept { return samples_[drive]; }
  [[nodiscard]] const Cia402Tracker& tracker(int drive) const noexcept { return trackers_[drive]; }
  [[nodiscard]] std::uint16_t lastControlword(int drive) const noexcept { return controlwords_[drive]; }
  [[nodiscard]] std::uint64_t malformed() const noexcept { return malformed_; }
  [[nodiscard]] int count() const noexcept { return count_; }

 private:
  std::array<std::uint8_t, kMaxDrives> nodes_{};
  int count_ = 0;
  PdoMapping tpdo_;
  PdoMapping rpdo_;
  std::array<DriveSample, kMaxDrives> samples_{};
  std::array<Cia402Tracker, kMaxDrives> trackers_{};
  std::array<std::uint16_t, kMaxDrives> controlwords_{};
  std::uint16_t mode_bits_ = 0;
  std::uint64_t malformed_ = 0;
};

}  // namespace ulel::hardware::canopen
