#pragma once
// On-disk encoding of the session time series (table session_samples).
//
// One row holds a chunk of consecutive stored samples of one session:
//   first_cycle   cycle index of the first sample
//   sample_count  n >= 1
//   cycle_stride  cycles between stored samples (1: lossless 1 kHz, 10: 100 Hz at a 1 kHz cycle)
//   t_first_s     session time of the first sample; sample k has
//                 cycle = first_cycle + k*cycle_stride and t_s = t_first_s + k*dt_s
//   dt_s          cycle_stride / sample_rate_hz
//   encoding      1 = float32, 2 = float64
//   channels      n records of 12 values, little-endian IEEE-754 (float32: 48 bytes, float64: 96 bytes):
//                   q_rad[0..2], qd_rad[0..2], u_Nm[0..2], tau_h_hat_Nm[0..2]
//   marks         run-length list of (phase, safety_flags): records of 9 bytes, little-endian
//                   uint32 offset (index of the first sample of the run, first record 0),
//                   uint8 phase (session::Phase), uint32 safety_flags
// Float32 keeps ~7 significant digits (1e-7 rad at 1 rad), far below sensor resolution, and makes a
// 30-minute lossless 1 kHz session ~87 MB; float64 round-trips bit-exactly at twice the size.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "ulel/session/telemetry.hpp"

namespace ulel::database {

enum class SampleEncoding : std::uint8_t { Float32 = 1, Float64 = 2 };

inline constexpr std::size_t kChannelsPerSample = 12;
inline constexpr std::size_t kMarkRecordBytes = 9;

/// One stored sample as read back (the recorded subset of session::TelemetrySample).
struct RecordedSample {
  std::uint64_t cycle = 0;
  double t_s = 0.0;
  session::Phase phase = session::Phase::Idle;
  std::uint32_t safety_flags = 0;
  std::array<double, kJoints> q_rad{};
  std::array<double, kJoints> qd_rad{};
  std::array<double, kJoints> u_Nm{};
  std::array<double, kJoints> tau_h_hat_Nm{};
};

[[nodiscard]] std::size_t bytesPerSample(SampleEncoding encoding) noexcept;

/// Appends the channel records of samples to out.
void encodeChannels(std::span<const session::TelemetrySample> samples, SampleEncoding encoding,
                    std::vector<std::byte>& out);
/// Appends the run-length (phase, safety_flags) records of samples to out.
void encodeMarks(std::span<const session::TelemetrySample> samples, std::vector<std::byte>& out);

/// Decodes one chunk row into out (appended). Throws DatabaseError if the blobs do not match
/// sample_count / encoding (corrupt row).
void decodeChunk(std::uint64_t first_cycle, std::size_t sample_count, std::uint64_t cycle_stride, double t_first_s,
                 double dt_s, SampleEncoding encoding, std::span<const std::byte> channels,
                 std::span<const std::byte> marks, std::vector<RecordedSample>& out);

}  // namespace ulel::database
