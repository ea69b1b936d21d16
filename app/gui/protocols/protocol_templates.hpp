#pragma once
// The templates of the protocols screen: the shipped example protocols (protocols/examples/*.json),
// embedded in the binary as Qt resources at :/protocols/examples (gui/shell/protocol_examples.qrc), so an installed
// station has them.
#include <QString>
#include <vector>

#include "ulel/protocols/prescription.hpp"

namespace ulel::app {

struct ProtocolTemplate {
  QString file;  ///< resource file name, e.g. "elbow-gentle-cpm.json"
  protocols::Prescription prescription;
};

/// Every embedded template, parsed (by file name). A template that does not parse is left out
/// (the protocols tests check that every shipped example parses and validates).
[[nodiscard]] std::vector<ProtocolTemplate> protocolTemplates();

}  // namespace ulel::app
