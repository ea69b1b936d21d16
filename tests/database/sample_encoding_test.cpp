// The chunk encoding is exactly what sample_encoding.hpp documents (checked
// against hand-written IEEE-754 little-endian bytes), and corrupt chunks are refused.
#include <gtest/gtest.h>

#include <vector>

#include "ulel/database/error.hpp"
#include "ulel/database/sample_encoding.hpp"

namespace ulel::database {
namespace {

std::vector<unsigned> bytesAt(const std::vector<std::byte>& b, std::size_t offset, std::size_t n) {
  std::vector<unsigned> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(static_cast<unsigned>(b.at(offset + i)));
  return out;
}

session::TelemetrySample knownSample() {
  session::TelemetrySample s;
  s.q_rad = {1.0, 0.0, 0.0};          // float32 1.0 = 0x3F800000
  s.qd_rad = {0.0, -2.0, 0.0};        // float32 -2.0 = 0xC0000000
  s.u_Nm = {0.5, 0.0, 0.0};           // float32 0.5 = 0x3F000000, float64 0.5 = 0x3FE0000000000000
  s.tau_h_hat_Nm = {0.0, 0.0, 0.25};  // float32 0.25 = 0x3E800000
  s.phase = session::Phase::Exercise;
  s.safety_flags = 0x01020304;
  return s;
}

TEST(SampleEncoding, Float32LayoutMatchesTheDocumentation) {
  const session::TelemetrySample s = knownSample();
  std::vector<std::byte> channels;
  encodeChannels({&s, 1}, SampleEncoding::Float32, channels);
  ASSERT_EQ(channels.size(), 48U);
  EXPECT_EQ(bytesAt(channels, 0, 4), (std::vector<unsigned>{0x00, 0x00, 0x80, 0x3F}));   // q_rad[0]
  EXPECT_EQ(bytesAt(channels, 16, 4), (std::vector<unsigned>{0x00, 0x00, 0x00, 0xC0}));  // qd_rad[1]
  EXPECT_EQ(bytesAt(channels, 24, 4), (std::vector<unsigned>{0x00, 0x00, 0x00, 0x3F}));  // u_Nm[0]
  EXPECT_EQ(bytesAt(channels, 44, 4), (std::vector<unsigned>{0x00, 0x00, 0x80, 0x3E}));  // tau_h_hat_Nm[2]
}

TEST(SampleEncoding, Float64LayoutMatchesTheDocumentation) {
  const session::TelemetrySample s = knownSample();
  std::vector<std::byte> channels;
  encodeChannels({&s, 1}, SampleEncoding::Float64, channels);
  ASSERT_EQ(channels.size(), 96U);
  EXPECT_EQ(bytesAt(channels, 48, 8), (std::vector<unsigned>{0, 0, 0, 0, 0, 0, 0xE0, 0x3F}));  // u_Nm[0]
}

TEST(SampleEncoding, MarksAreRunLengthRecords) {
  std::vector<session::TelemetrySample> s(5, knownSample());
  s[3].phase = session::Phase::RampOut;
  s[4].phase = session::Phase::RampOut;
  std::vector<std::byte> marks;
  encodeMarks(s, marks);
  ASSERT_EQ(marks.size(), 2 * kMarkRecordBytes);
  const unsigned exercise = static_cast<unsigned>(session::Phase::Exercise);
  const unsigned ramp_out = static_cast<unsigned>(session::Phase::RampOut);
  EXPECT_EQ(bytesAt(marks, 0, 9), (std::vector<unsigned>{0, 0, 0, 0, exercise, 0x04, 0x03, 0x02, 0x01}));
  EXPECT_EQ(bytesAt(marks, 9, 9), (std::vector<unsigned>{3, 0, 0, 0, ramp_out, 0x04, 0x03, 0x02, 0x01}));

  std::vector<std::byte> channels;
  encodeChannels(s, SampleEncoding::Float32, channels);
  std::vector<RecordedSample> out;
  decodeChunk(100, 5, 10, 0.1, 0.01, SampleEncoding::Float32, channels, marks, out);
  ASSERT_EQ(out.size(), 5U);
  EXPECT_EQ(out[4].cycle, 140U);
  EXPECT_NEAR(out[4].t_s, 0.14, 1e-15);
  EXPECT_EQ(out[2].phase, session::Phase::Exercise);
  EXPECT_EQ(out[3].phase, session::Phase::RampOut);
  EXPECT_EQ(out[0].safety_flags, 0x01020304U);
  EXPECT_EQ(out[1].qd_rad[1], -2.0);
}

TEST(SampleEncoding, CorruptChunksAreRefused) {
  const session::TelemetrySample s = knownSample();
  std::vector<std::byte> channels, marks;
  encodeChannels({&s, 1}, SampleEncoding::Float32, channels);
  encodeMarks({&s, 1}, marks);
  std::vector<RecordedSample> out;
  EXPECT_THROW(decodeChunk(0, 2, 1, 0, 1e-3, SampleEncoding::Float32, channels, marks, out), DatabaseError);
  EXPECT_THROW(decodeChunk(0, 1, 1, 0, 1e-3, SampleEncoding::Float64, channels, marks, out), DatabaseError);
  EXPECT_THROW(decodeChunk(0, 1, 1, 0, 1e-3, SampleEncoding::Float32, channels, {}, out), DatabaseError);
  EXPECT_THROW(decodeChunk(0, 1, 1, 0, 1e-3, static_cast<SampleEncoding>(9), channels, marks, out), DatabaseError);

  std::vector<session::TelemetrySample> two(2, knownSample());
  two[1].phase = session::Phase::RampOut;
  channels.clear();
  marks.clear();
  encodeChannels(two, SampleEncoding::Float32, channels);
  encodeMarks(two, marks);
  ASSERT_EQ(marks.size(), 18U);
  marks[9] = std::byte{7};  // second run starting beyond the chunk
  EXPECT_THROW(decodeChunk(0, 2, 1, 0, 1e-3, SampleEncoding::Float32, channels, marks, out), DatabaseError);
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace ulel::database
