#include "ulel/hardware/canopen/sdo_client.hpp"

#include <cstdio>
#include <stdexcept>
#include <utility>

#include "ulel/hardware/canopen/cob_id.hpp"
#include "ulel/hardware/canopen/sdo_abort.hpp"
#include "ulel/hardware/canopen/sdo_frame.hpp"

namespace ulel::hardware::canopen {

namespace {
std::uint32_t le32(const std::uint8_t* p) noexcept {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
}  // namespace

const char* toString(SdoResult r) noexcept {
  switch (r) {
    case SdoResult::Idle:
      return "idle";
    case SdoResult::InProgress:
      return "in progress";
    case SdoResult::Done:
      return "done";
    case SdoResult::Aborted:
      return "aborted by the server";
    case SdoResult::Timeout:
      return "timed out";
    case SdoResult::ProtocolError:
      return "protocol error";
  }
  return "?";
}

std::vector<std::uint8_t> leBytes(std::uint64_t value, int bytes) {
  if (bytes < 1 || bytes > 8) throw std::invalid_argument("leBytes: byte count must be 1..8");
  std::vector<std::uint8_t> out(static_cast<std::size_t>(bytes));
  for (int i = 0; i < bytes; ++i) out[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(value >> (8 * i));
  return out;
}

std::uint64_t fromLeBytes(const std::vector<std::uint8_t>& bytes) noexcept {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < bytes.size() && i < 8; ++i) v |= static_cast<std::uint64_t>(bytes[i]) << (8 * i);
  return v;
}

SdoClient::SdoClient(int node, std::int64_t timeout_ns) : node_(checkedNodeId(node, "SDO node id")) {
  if (timeout_ns <= 0) throw std::invalid_argument("SDO timeout must be > 0");
  timeout_ns_ = timeout_ns;
}

can_frame SdoClient::request(std::uint8_t cs) const noexcept {
  return sdoFrame(sdoRequestCobId(node_), cs, index_, sub_);
}

void SdoClient::begin(Phase phase, std::uint16_t index, std::uint8_t sub, std::int64_t now_ns) {
  if (busy()) throw std::logic_error("SDO client: a transfer is already in progress");
  phase_ = phase;
  result_ = SdoResult::InProgress;
  index_ = index;
  sub_ = sub;
  deadline_ns_ = now_ns + timeout_ns_;
  toggle_ = false;
  expected_size_.reset();
  sent_ = 0;
  last_segment_sent_ = false;
  abort_code_ = 0;
}

can_frame SdoClient::startUpload(std::uint16_t index, std::uint8_t sub, std::int64_t now_ns) {
  begin(Phase::UploadInitiate, index, sub, now_ns);
  upload_ = true;
  data_.clear();
  return request(0x40);
}

can_frame SdoClient::startDownload(std::uint16_t index, std::uint8_t sub, std::vector<std::uint8_t> data,
                                   std::int64_t now_ns) {
  if (data.empty()) throw std::invalid_argument("SDO download: no data");
  if (data.size() > 0xFFFFFFFFU) throw std::invalid_argument("SDO download: more than 2^32-1 bytes");
  begin(Phase::DownloadInitiate, index, sub, now_ns);
  upload_ = false;
  data_ = std::move(data);
  if (data_.size() <= 4) {
    const auto n = static_cast<std::uint8_t>(4 - data_.size());
    can_frame f = request(static_cast<std::uint8_t>(0x23 | (n << 2)));  // ccs=1, e=1, s=1
    for (std::size_t i = 0; i < data_.size(); ++i) f.data[4 + i] = data_[i];
    return f;
  }
  can_frame f = request(0x21);  // ccs=1, e=0, s=1: size in bytes 4-7
  const auto size = static_cast<std::uint32_t>(data_.size());
  for (int i = 0; i < 4; ++i) f.data[4 + i] = static_cast<std::uint8_t>(size >> (8 * i));
  return f;
}

can_frame SdoClient::nextDownloadSegment() {
  const std::size_t remaining = data_.size() - sent_;
  const std::size_t k = remaining < 7 ? remaining : 7;
  const bool last = sent_ + k == data_.size();
  can_frame f{};
  f.can_id = sdoRequestCobId(node_);
  f.len = 8;
  f.data[0] = static_cast<std::uint8_t>((toggle_ ? 0x10 : 0x00) | ((7 - k) << 1) | (last ? 1 : 0));
  for (std::size_t i = 0; i < k; ++i) f.data[1 + i] = data_[sent_ + i];
  sent_ += k;
  last_segment_sent_ = last;
  return f;
}

SdoClient::Step SdoClient::abortWith(std::uint32_t code, SdoResult result) {
  can_frame f = request(0x80);
  for (int i = 0; i < 4; ++i) f.data[4 + i] = static_cast<std::uint8_t>(code >> (8 * i));
  abort_code_ = code;
  result_ = result;
  phase_ = Phase::None;
  return Step{result, f};
}

SdoClient::Step SdoClient::poll(std::int64_t now_ns) {
  if (!busy()) return Step{result_, std::nullopt};
  if (now_ns > deadline_ns_) return abortWith(sdo_abort::kTimedOut, SdoResult::Timeout);
  return Step{result_, std::nullopt};
}

SdoClient::Step SdoClient::onFrame(const can_frame& frame, std::int64_t now_ns) {
  if (!busy() || (frame.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_ERR_FLAG)) != 0 ||
      frame.can_id != sdoResponseCobId(node_)) {
    return Step{result_, std::nullopt};
  }
  if (now_ns > deadline_ns_) return abortWith(sdo_abort::kTimedOut, SdoResult::Timeout);
  if (frame.len != 8) return abortWith(sdo_abort::kGeneralError, SdoResult::ProtocolError);
  const std::uint8_t cs = frame.data[0];
  const std::uint16_t index = static_cast<std::uint16_t>(frame.data[1] | (frame.data[2] << 8));
  const std::uint8_t sub = frame.data[3];
  if (cs == 0x80) {  // abort from the server (for our object; an abort for another one is still fatal)
    abort_code_ = le32(&frame.data[4]);
    result_ = SdoResult::Aborted;
    phase_ = Phase::None;
    return Step{result_, std::nullopt};
  }
  const int scs = cs >> 5;
  deadline_ns_ = now_ns + timeout_ns_;
  switch (phase_) {
    case Phase::UploadInitiate: {
      if (scs != 2) return abortWith(sdo_abort::kCommandSpecifierInvalid, SdoResult::ProtocolError);
      if (index != index_ || sub != sub_) return abortWith(sdo_abort::kGeneralError, SdoResult::ProtocolError);
      const bool expedited = (cs & 0x02) != 0;
      const bool sized = (cs & 0x01) != 0;
      if (expedited) {
        const int n = sized ? 4 - ((cs >> 2) & 0x3) : 4;
        data_.assign(frame.data + 4, frame.data + 4 + n);
        result_ = SdoResult::Done;
        phase_ = Phase::None;
        return Step{result_, std::nullopt};
      }
      if (sized) expected_size_ = le32(&frame.data[4]);
      phase_ = Phase::UploadSegment;
      toggle_ = false;
      return Step{result_, request(0x60)};
    }
    case Phase::UploadSegment: {
      if (scs != 0) return abortWith(sdo_abort::kCommandSpecifierInvalid, SdoResult::ProtocolError);
      if (((cs & 0x10) != 0) != toggle_) return abortWith(sdo_abort::kToggleBitNotAlternated, SdoResult::ProtocolError);
      const int k = 7 - ((cs >> 1) & 0x7);
      data_.insert(data_.end(), frame.data + 1, frame.data + 1 + k);
      if (expected_size_ && data_.size() > *expected_size_) {
        return abortWith(sdo_abort::kLengthTooHigh, SdoResult::ProtocolError);
      }
      if (cs & 0x01) {
        if (expected_size_ && data_.size() != *expected_size_) {
          return abortWith(sdo_abort::kLengthMismatch, SdoResult::ProtocolError);
        }
        result_ = SdoResult::Done;
        phase_ = Phase::None;
        return Step{result_, std::nullopt};
      }
      toggle_ = !toggle_;
      return Step{result_, request(static_cast<std::uint8_t>(0x60 | (toggle_ ? 0x10 : 0x00)))};
    }
    case Phase::DownloadInitiate: {
      if (scs != 3) return abortWith(sdo_abort::kCommandSpecifierInvalid, SdoResult::ProtocolError);
      if (index != index_ || sub != sub_) return abortWith(sdo_abort::kGeneralError, SdoResult::ProtocolError);
      if (data_.size() <= 4) {
        result_ = SdoResult::Done;
        phase_ = Phase::None;
        return Step{result_, std::nullopt};
      }
      phase_ = Phase::DownloadSegment;
      toggle_ = false;
      return Step{result_, nextDownloadSegment()};
    }
    case Phase::DownloadSegment: {
      if (scs != 1) return abortWith(sdo_abort::kCommandSpecifierInvalid, SdoResult::ProtocolError);
      if (((cs & 0x10) != 0) != toggle_) return abortWith(sdo_abort::kToggleBitNotAlternated, SdoResult::ProtocolError);
      if (last_segment_sent_) {
        result_ = SdoResult::Done;
        phase_ = Phase::None;
        return Step{result_, std::nullopt};
      }
      toggle_ = !toggle_;
      return Step{result_, nextDownloadSegment()};
    }
    case Phase::None:
      break;
  }
  return Step{result_, std::nullopt};
}

std::string SdoClient::errorMessage() const {
  if (result_ != SdoResult::Aborted && result_ != SdoResult::Timeout && result_ != SdoResult::ProtocolError) {
    return {};
  }
  char head[96];
  std::snprintf(head, sizeof head, "SDO %s 0x%04X:%02X on node %u: ", upload_ ? "upload" : "download", index_, sub_,
                static_cast<unsigned>(node_));
  char code[16];
  std::snprintf(code, sizeof code, "0x%08X ", abort_code_);
  std::string msg = head;
  switch (result_) {
    case SdoResult::Aborted:
      msg += "aborted by the drive: ";
      break;
    case SdoResult::Timeout:
      msg += "no response (the client aborted): ";
      break;
    default:
      msg += "protocol error (the client aborted): ";
      break;
  }
  return msg + code + describeSdoAbort(abort_code_);
}

}  // namespace ulel::hardware::canopen
