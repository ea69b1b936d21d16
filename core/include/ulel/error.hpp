#pragma once
// Errors below the application layer carry a stable code and named parameters beside their
// English sentence (what()), so a front end can show them in the user's language:
//   code "protocol.range.below_device_limit", params {joint: "elbow", value_rad: 0.1, limit_rad: 0.26}.
// Codes are lower-case dotted names, stable across releases (front ends key translations on
// them). Parameters are SI: angles in rad (name ends in _rad), speeds in rad/s (_radps); the
// front end converts for display. An error that gathers several problems (a refused protocol)
// lists each as a detail with its own code and parameters. Not for the RT path.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace ulel {

using ErrorValue = std::variant<std::int64_t, double, std::string>;

struct ErrorParam {
  std::string name;
  ErrorValue value;
};

/// One coded problem: its code, parameters and English text.
struct CodedMessage {
  std::string code;
  std::vector<ErrorParam> params;
  std::string text;
};

/// The parameter named `name` of `params`, or nullptr.
[[nodiscard]] inline const ErrorValue* findParam(const std::vector<ErrorParam>& params,
                                                 std::string_view name) noexcept {
  for (const ErrorParam& p : params) {
    if (p.name == name) return &p.value;
  }
  return nullptr;
}

class CodedError : public std::runtime_error {
 public:
  /// english: the complete English sentence what() returns.
  CodedError(std::string code, std::vector<ErrorParam> params, const std::string& english,
             std::vector<CodedMessage> details = {})
      : std::runtime_error(english),
        payload_(std::make_shared<const Payload>(Payload{std::move(code), std::move(params), std::move(details)})) {}

  [[nodiscard]] const std::string& code() const noexcept { return payload_->code; }
  [[nodiscard]] const std::vector<ErrorParam>& params() const noexcept { return payload_->params; }
  [[nodiscard]] const ErrorValue* param(std::string_view name) const noexcept {
    return findParam(payload_->params, name);
  }
  /// The individual problems of an error that gathers several (empty otherwise).
  [[nodiscard]] const std::vector<CodedMessage>& details() const noexcept { return payload_->details; }

 private:
  struct Payload {
    std::string code;
    std::vector<ErrorParam> params;
    std::vector<CodedMessage> details;
  };
  std::shared_ptr<const Payload> payload_;  // shared: copying an exception does not throw
};

}  // namespace ulel
