#pragma once
// The one exception type of ulel::protocols: an invalid prescription, a malformed
// protocol file, or a start pose the device cannot accept. Thrown only outside the
// RT path (construction, parsing, validation); the message names the field, joint
// and bound.
#include <stdexcept>

namespace ulel::protocols {

class ProtocolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace ulel::protocols
