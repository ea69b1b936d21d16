#pragma once
// SDO client (CiA 301 §7.2.4.3): expedited and segmented upload (read) and
// download (write) as a state machine over frames, independent of the transport.
// Not RT (it allocates for the data); the master runs it during configuration,
// never from the cyclic (RT) thread.
//
// Frames (client request on 0x600 + node, server response on 0x580 + node),
// byte 0 = command specifier:
//   initiate download  ccs=1: 001x nnes   expedited 4/3/2/1 bytes: 0x23/0x27/0x2B/0x2F;
//                                         segmented with size: 0x21 + size (LE32) in bytes 4-7
//     response         scs=3: 0x60
//   download segment   ccs=0: 000t nnnc   (n = 7 - bytes in the segment, c = last)
//     response         scs=1: 001t 0000
//   initiate upload    ccs=2: 0x40
//     response         scs=2: 010x nnes   expedited: data in bytes 4-7; segmented: size in bytes 4-7
//   upload segment     ccs=3: 011t 0000
//     response         scs=0: 000t nnnc
//   abort              cs=4:  0x80 + index + sub-index + abort code (LE32)
// Bytes 1-2 carry the index (little endian), byte 3 the sub-index.
//
// Timeouts: every request restarts a deadline of `timeout_ns`; poll() past it
// aborts the transfer (0x05040000) and returns the abort frame to send. A transfer
// therefore ends after at most (segments + 1) x timeout_ns.
#include <linux/can.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ulel::hardware::canopen {

enum class SdoResult : std::uint8_t {
  Idle,           ///< no transfer started
  InProgress,     ///< waiting for the server
  Done,           ///< completed; data() holds the uploaded bytes
  Aborted,        ///< the server aborted; abortCode() says why
  Timeout,        ///< no response within the timeout; the client sent an abort
  ProtocolError,  ///< the server broke the protocol; the client sent an abort (abortCode())
};
[[nodiscard]] const char* toString(SdoResult r) noexcept;

class SdoClient {
 public:
  struct Step {
    SdoResult result = SdoResult::InProgress;
    std::optional<can_frame> send;  ///< the frame the caller must transmit now, if any
  };

  /// Throws std::invalid_argument for a node id outside 1..127 or a timeout <= 0.
  SdoClient(int node, std::int64_t timeout_ns);

  /// Starts reading index:sub. Throws std::logic_error while a transfer is in progress.
  [[nodiscard]] can_frame startUpload(std::uint16_t index, std::uint8_t sub, std::int64_t now_ns);
  /// Starts writing `data` (1 byte or more) to index:sub; expedited up to 4 bytes, segmented above.
  /// Throws std::invalid_argument for empty data, std::logic_error while a transfer is in progress.
  [[nodiscard]] can_frame startDownload(std::uint16_t index, std::uint8_t sub, std::vector<std::uint8_t> data,
                                        std::int64_t now_ns);
  /// Feeds a received frame; frames other than this node's SDO response are ignored.
  [[nodiscard]] Step onFrame(const can_frame& frame, std::int64_t now_ns);
  /// Checks the deadline.
  [[nodiscard]] Step poll(std::int64_t now_ns);

  [[nodiscard]] SdoResult result() const noexcept { return result_; }
  [[nodiscard]] bool busy() const noexcept { return result_ == SdoResult::InProgress; }
  [[nodiscard]] const std::vector<std::uint8_t>& data() const noexcept { return data_; }
  [[nodiscard]] std::uint32_t abortCode() const noexcept { return abort_code_; }
  /// "SDO upload 0x6060:00 on node 3: aborted by the drive: 0x06020000 Object does not exist in the object
  /// dictionary", "" while none.
  [[nodiscard]] std::string errorMessage() const;
  [[nodiscard]] std::uint8_t node() const noexcept { return node_; }

 private:
  enum class Phase : std::uint8_t { None, UploadInitiate, UploadSegment, DownloadInitiate, DownloadSegment };
  [[nodiscard]] can_frame request(std::uint8_t cs) const noexcept;
  [[nodiscard]] Step abortWith(std::uint32_t code, SdoResult result);
  [[nodiscard]] can_frame nextDownloadSegment();
  void begin(Phase phase, std::uint16_t index, std::uint8_t sub, std::int64_t now_ns);

  std::uint8_t node_;
  std::int64_t timeout_ns_;
  Phase phase_ = Phase::None;
  SdoResult result_ = SdoResult::Idle;
  std::uint16_t index_ = 0;
  std::uint8_t sub_ = 0;
  std::int64_t deadline_ns_ = 0;
  bool toggle_ = false;
  std::optional<std::uint32_t> expected_size_;
  std::vector<std::uint8_t> data_;
  std::size_t sent_ = 0;  // download: bytes already sent
  bool last_segment_sent_ = false;
  std::uint32_t abort_code_ = 0;
  bool upload_ = false;
};

/// Little-endian helpers for SDO payloads.
[[nodiscard]] std::vector<std::uint8_t> leBytes(std::uint64_t value, int bytes);
[[nodiscard]] std::uint64_t fromLeBytes(const std::vector<std::uint8_t>& bytes) noexcept;

}  // namespace ulel::hardware::canopen
