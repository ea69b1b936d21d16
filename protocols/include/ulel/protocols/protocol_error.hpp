#pragma once
// The one exception type of ulel::protocols: an invalid prescription, a malformed
// protocol file, or a start pose the device cannot accept. Thrown only outside the
// RT path (construction, parsing, validation). A CodedError: a stable code
// ("protocol.file.unknown_field", "protocol.refused", ...) with parameters (angles in rad),
// and the English message (what()) naming the field, joint and bound. A refused
// prescription lists each problem as a detail (validation.hpp's issue codes).
#include <string>
#include <utility>
#include <vector>

#include "ulel/error.hpp"

namespace ulel::protocols {

class ProtocolError : public CodedError {
 public:
  using CodedError::CodedError;
};

/// The same error about the file at `path`: its code and details kept, the path added as the
/// first parameter ("path") and in front of the message.
[[nodiscard]] inline ProtocolError withPath(const ProtocolError& e, const std::string& path) {
  std::vector<ErrorParam> params{{"path", path}};
  params.insert(params.end(), e.params().begin(), e.params().end());
  return ProtocolError(e.code(), std::move(params), path + ": " + e.what(), e.details());
}

}  // namespace ulel::protocols
