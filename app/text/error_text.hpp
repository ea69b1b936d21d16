#pragma once
// Coded errors of the lower layers (ulel/error.hpp) as text in the user's language. The English
// text is written once, by the lower layer (what()); the translations key on the stable code
// (context "error", source text the code itself), their {placeholders} filled from the error's
// parameters. Angles arrive in rad and are shown in degrees ({value_deg} from value_rad,
// {limit_degps} from limit_radps, ...), numbers in the locale's format, joints by their
// translated names. Where the user's language has no translation of a code (English), the
// error's own English sentence is shown unchanged.
#include <QString>
#include <span>
#include <string>
#include <vector>

#include "ulel/error.hpp"

namespace ulel::app {

/// Every code the lower layers throw ("protocol.range.below_device_limit", ...), each the source
/// text of its translation.
[[nodiscard]] std::span<const char* const> errorCodes() noexcept;

/// The error in the user's language; a refused protocol lists each of its details.
[[nodiscard]] QString errorText(const CodedError& error);
/// One coded message; `english` is shown where no translation applies.
[[nodiscard]] QString errorText(const std::string& code, const std::vector<ErrorParam>& params,
                                const std::string& english);

}  // namespace ulel::app
