#include "ulel/hardware/canopen/sdo_server.hpp"

#include <utility>

#include "ulel/hardware/canopen/cob_id.hpp"
#include "ulel/hardware/canopen/sdo_abort.hpp"
#include "ulel/hardware/canopen/sdo_frame.hpp"

namespace ulel::hardware::canopen {

void ObjectDictionary::add(std::uint16_t index, std::uint8_t sub, std::vector<std::uint8_t> value, OdAccess access,
                           bool fixed_size, WriteCheck check) {
  entries_[key(index, sub)] = Entry{std::move(value), access, fixed_size, std::move(check)};
}

void ObjectDictionary::addNumber(std::uint16_t index, std::uint8_t sub, std::uint64_t value, int bytes, OdAccess access,
                                 WriteCheck check) {
  std::vector<std::uint8_t> v(static_cast<std::size_t>(bytes));
  for (int i = 0; i < bytes; ++i) v[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(value >> (8 * i));
  add(index, sub, std::move(v), access, true, std::move(check));
}

std::uint32_t ObjectDictionary::find(std::uint16_t index, std::uint8_t sub, const Entry*& out) const {
  const auto it = entries_.find(key(index, sub));
  if (it != entries_.end()) {
    out = &it->second;
    return 0;
  }
  // Does the object exist with other sub-indices?
  const auto lo = entries_.lower_bound(key(index, 0));
  if (lo != entries_.end() && (lo->first >> 8) == index) return sdo_abort::kSubIndexDoesNotExist;
  return sdo_abort::kObjectDoesNotExist;
}

std::uint32_t ObjectDictionary::read(std::uint16_t index, std::uint8_t sub, std::vector<std::uint8_t>& out) const {
  const Entry* e = nullptr;
  if (const std::uint32_t code = find(index, sub, e)) return code;
  if (e->access == OdAccess::WriteOnly) return sdo_abort::kWriteOnly;
  out = e->value;
  return 0;
}

std::uint32_t ObjectDictionary::write(std::uint16_t index, std::uint8_t sub, const std::vector<std::uint8_t>& value) {
  const Entry* found = nullptr;
  if (const std::uint32_t code = find(index, sub, found)) return code;
  Entry& e = entries_[key(index, sub)];
  if (e.access == OdAccess::ReadOnly) return sdo_abort::kReadOnly;
  if (e.fixed_size && value.size() != e.value.size()) {
    return value.size() > e.value.size() ? sdo_abort::kLengthTooHigh : sdo_abort::kLengthTooLow;
  }
  if (e.check) {
    if (const std::uint32_t code = e.check(value)) return code;
  }
  e.value = value;
  return 0;
}

std::optional<std::uint64_t> ObjectDictionary::number(std::uint16_t index, std::uint8_t sub) const {
  const auto it = entries_.find(key(index, sub));
  if (it == entries_.end()) return std::nullopt;
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < it->second.value.size() && i < 8; ++i) {
    v |= static_cast<std::uint64_t>(it->second.value[i]) << (8 * i);
  }
  return v;
}

void ObjectDictionary::setNumber(std::uint16_t index, std::uint8_t sub, std::uint64_t value) {
  auto it = entries_.find(key(index, sub));
  if (it == entries_.end()) return;
  for (std::size_t i = 0; i < it->second.value.size(); ++i) {
    it->second.value[i] = static_cast<std::uint8_t>(value >> (8 * i));
  }
}

SdoServer::SdoServer(int node, ObjectDictionary& od) : node_(checkedNodeId(node, "SDO server node id")), od_(od) {}

can_frame SdoServer::response(std::uint8_t cs) const noexcept {
  return sdoFrame(sdoResponseCobId(node_), cs, index_, sub_);
}

can_frame SdoServer::abort(std::uint16_t index, std::uint8_t sub, std::uint32_t code) {
  index_ = index;
  sub_ = sub;
  phase_ = Phase::None;
  can_frame f = response(0x80);
  for (int i = 0; i < 4; ++i) f.data[4 + i] = static_cast<std::uint8_t>(code >> (8 * i));
  return f;
}

std::optional<can_frame> SdoServer::onFrame(const can_frame& req) {
  if ((req.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_ERR_FLAG)) != 0 || req.can_id != sdoRequestCobId(node_)) {
    return std::nullopt;
  }
  if (req.len != 8) return abort(index_, sub_, sdo_abort::kGeneralError);
  const std::uint8_t cs = req.data[0];
  const int ccs = cs >> 5;
  const auto index = static_cast<std::uint16_t>(req.data[1] | (req.data[2] << 8));
  const std::uint8_t sub = req.data[3];
  if (ccs == 4) {  // the client aborts: end silently
    phase_ = Phase::None;
    return std::nullopt;
  }
  switch (ccs) {
    case 2: {  // initiate upload
      std::vector<std::uint8_t> value;
      if (const std::uint32_t code = od_.read(index, sub, value)) return abort(index, sub, code);
      index_ = index;
      sub_ = sub;
      if (!value.empty() && value.size() <= 4) {
        phase_ = Phase::None;
        can_frame f = response(static_cast<std::uint8_t>(0x43 | ((4 - value.size()) << 2)));
        for (std::size_t i = 0; i < value.size(); ++i) f.data[4 + i] = value[i];
        return f;
      }
      phase_ = Phase::Upload;
      buffer_ = std::move(value);
      offset_ = 0;
      toggle_ = false;
      can_frame f = response(0x41);
      const auto size = static_cast<std::uint32_t>(buffer_.size());
      for (int i = 0; i < 4; ++i) f.data[4 + i] = static_cast<std::uint8_t>(size >> (8 * i));
      return f;
    }
    case 3: {  // upload segment
      if (phase_ != Phase::Upload) return abort(index_, sub_, sdo_abort::kCommandSpecifierInvalid);
      if (((cs & 0x10) != 0) != toggle_) return abort(index_, sub_, sdo_abort::kToggleBitNotAlternated);
      const std::size_t remaining = buffer_.size() - offset_;
      const std::size_t k = remaining < 7 ? remaining : 7;
      const bool last = offset_ + k == buffer_.size();
      can_frame f{};
      f.can_id = sdoResponseCobId(node_);
      f.len = 8;
      f.data[0] = static_cast<std::uint8_t>((toggle_ ? 0x10 : 0x00) | ((7 - k) << 1) | (last ? 1 : 0));
      for (std::size_t i = 0; i < k; ++i) f.data[1 + i] = buffer_[offset_ + i];
      offset_ += k;
      toggle_ = !toggle_;
      if (last) phase_ = Phase::None;
      return f;
    }
    case 1: {  // initiate download
      index_ = index;
      sub_ = sub;
      const bool expedited = (cs & 0x02) != 0;
      const bool sized = (cs & 0x01) != 0;
      if (expedited) {
        const std::size_t n = sized ? 4 - ((cs >> 2) & 0x3) : 4;
        const std::vector<std::uint8_t> value(req.data + 4, req.data + 4 + n);
        if (const std::uint32_t code = od_.write(index, sub, value)) return abort(index, sub, code);
        phase_ = Phase::None;
        return response(0x60);
      }
      // Segmented: check the target exists and is writable before taking the data.
      std::vector<std::uint8_t> probe;
      const std::uint32_t code = od_.read(index, sub, probe);
      if (code != 0 && code != sdo_abort::kWriteOnly) return abort(index, sub, code);
      phase_ = Phase::Download;
      buffer_.clear();
      toggle_ = false;
      expected_size_.reset();
      if (sized) {
        expected_size_ = static_cast<std::uint32_t>(req.data[4] | (req.data[5] << 8) | (req.data[6] << 16) |
                                                    (static_cast<std::uint32_t>(req.data[7]) << 24));
      }
      return response(0x60);
    }
    case 0: {  // download segment
      if (phase_ != Phase::Download) return abort(index_, sub_, sdo_abort::kCommandSpecifierInvalid);
      if (((cs & 0x10) != 0) != toggle_) return abort(index_, sub_, sdo_abort::kToggleBitNotAlternated);
      const std::size_t k = 7 - ((cs >> 1) & 0x7);
      buffer_.insert(buffer_.end(), req.data + 1, req.data + 1 + k);
      can_frame ack = response(static_cast<std::uint8_t>(0x20 | (toggle_ ? 0x10 : 0x00)));
      ack.data[1] = ack.data[2] = ack.data[3] = 0;  // a segment response carries no multiplexer
      toggle_ = !toggle_;
      if (cs & 0x01) {
        phase_ = Phase::None;
        if (expected_size_ && buffer_.size() != *expected_size_) {
          return abort(index_, sub_, sdo_abort::kLengthMismatch);
        }
        if (const std::uint32_t code = od_.write(index_, sub_, buffer_)) return abort(index_, sub_, code);
      }
      return ack;
    }
    default:
      return abort(index, sub, sdo_abort::kCommandSpecifierInvalid);
  }
}

}  // namespace ulel::hardware::canopen
