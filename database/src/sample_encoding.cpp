#include "ulel/database/sample_encoding.hpp"

#include <bit>
#include <cstring>
#include <string>

#include "ulel/database/error.hpp"

namespace ulel::database {
namespace {

template <typename U>
void putLE(U value, std::vector<std::byte>& out) {
  for (std::size_t i = 0; i < sizeof(U); ++i) out.push_back(static_cast<std::byte>((value >> (8 * i)) & 0xffU));
}

template <typename U>
U getLE(std::span<const std::byte> in, std::size_t offset) {
  U value = 0;
  for (std::size_t i = 0; i < sizeof(U); ++i) value |= static_cast<U>(static_cast<U>(in[offset + i]) << (8 * i));
  return value;
}

template <typename F, typename U>
void encodeAll(std::span<const session::TelemetrySample> samples, std::vector<std::byte>& out) {
  const std::size_t start = out.size();
  out.resize(start + samples.size() * kChannelsPerSample * sizeof(F));
  std::byte* dst = out.data() + start;
  for (const auto& s : samples) {
    for (const auto* channel : {&s.q_rad, &s.qd_rad, &s.u_Nm, &s.tau_h_hat_Nm}) {
      for (double v : *channel) {
        const U bits = std::bit_cast<U>(static_cast<F>(v));
        if constexpr (std::endian::native == std::endian::little) {
          std::memcpy(dst, &bits, sizeof(U));
        } else {
          for (std::size_t i = 0; i < sizeof(U); ++i) dst[i] = static_cast<std::byte>((bits >> (8 * i)) & 0xffU);
        }
        dst += sizeof(U);
      }
    }
  }
}

template <typename F, typename U>
void decodeAll(std::span<const std::byte> in, std::size_t first, std::size_t n, std::vector<RecordedSample>& out) {
  std::size_t offset = 0;
  for (std::size_t k = 0; k < n; ++k) {
    RecordedSample& s = out[first + k];
    for (auto* channel : {&s.q_rad, &s.qd_rad, &s.u_Nm, &s.tau_h_hat_Nm}) {
      for (double& v : *channel) {
        U bits;
        if constexpr (std::endian::native == std::endian::little) {
          std::memcpy(&bits, in.data() + offset, sizeof(U));
        } else {
          bits = getLE<U>(in, offset);
        }
        v = static_cast<double>(std::bit_cast<F>(bits));
        offset += sizeof(U);
      }
    }
  }
}

}  // namespace

std::size_t bytesPerSample(SampleEncoding encoding) noexcept {
  return kChannelsPerSample * (encoding == SampleEncoding::Float32 ? sizeof(float) : sizeof(double));
}

void encodeChannels(std::span<const session::TelemetrySample> samples, SampleEncoding encoding,
                    std::vector<std::byte>& out) {
  static_assert(sizeof(float) == 4 && sizeof(double) == 8);
  if (encoding == SampleEncoding::Float32) {
    encodeAll<float, std::uint32_t>(samples, out);
  } else {
    encodeAll<double, std::uint64_t>(samples, out);
  }
}

void encodeMarks(std::span<const session::TelemetrySample> samples, std::vector<std::byte>& out) {
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const auto& s = samples[k];
    if (k > 0 && s.phase == samples[k - 1].phase && s.safety_flags == samples[k - 1].safety_flags) continue;
    putLE<std::uint32_t>(static_cast<std::uint32_t>(k), out);
    out.push_back(static_cast<std::byte>(s.phase));
    putLE<std::uint32_t>(s.safety_flags, out);
  }
}

void decodeChunk(std::uint64_t first_cycle, std::size_t sample_count, std::uint64_t cycle_stride, double t_first_s,
                 double dt_s, SampleEncoding encoding, std::span<const std::byte> channels,
                 std::span<const std::byte> marks, std::vector<RecordedSample>& out) {
  const std::string where = "session_samples chunk at cycle " + std::to_string(first_cycle);
  if (encoding != SampleEncoding::Float32 && encoding != SampleEncoding::Float64) {
    throw DatabaseError(where + ": unknown sample encoding");
  }
  if (channels.size() != sample_count * bytesPerSample(encoding)) {
    throw DatabaseError(where + ": channel blob has " + std::to_string(channels.size()) + " bytes, expected " +
                        std::to_string(sample_count * bytesPerSample(encoding)));
  }
  if (marks.empty() || marks.size() % kMarkRecordBytes != 0 || getLE<std::uint32_t>(marks, 0) != 0) {
    throw DatabaseError(where + ": malformed marks blob");
  }
  const std::size_t first = out.size();
  out.resize(first + sample_count);
  for (std::size_t k = 0; k < sample_count; ++k) {
    out[first + k].cycle = first_cycle + k * cycle_stride;
    out[first + k].t_s = t_first_s + static_cast<double>(k) * dt_s;
  }
  if (encoding == SampleEncoding::Float32) {
    decodeAll<float, std::uint32_t>(channels, first, sample_count, out);
  } else {
    decodeAll<double, std::uint64_t>(channels, first, sample_count, out);
  }
  const std::size_t runs = marks.size() / kMarkRecordBytes;
  for (std::size_t r = 0; r < runs; ++r) {
    const std::size_t begin = getLE<std::uint32_t>(marks, r * kMarkRecordBytes);
    const std::size_t end = r + 1 < runs ? getLE<std::uint32_t>(marks, (r + 1) * kMarkRecordBytes) : sample_count;
    if (begin >= end || end > sample_count) {
      out.resize(first);  // leave out as it was
      throw DatabaseError(where + ": marks out of order");
    }
    const auto phase = static_cast<session::Phase>(static_cast<std::uint8_t>(marks[r * kMarkRecordBytes + 4]));
    const auto flags = getLE<std::uint32_t>(marks, r * kMarkRecordBytes + 5);
    for (std::size_t k = begin; k < end; ++k) {
      out[first + k].phase = phase;
      out[first + k].safety_flags = flags;
    }
  }
}

}  // namespace ulel::database
