#pragma once
// Why the station's database cannot be opened or used, in the user's words (context
// "ulel::storage"): the file is missing, foreign, newer, damaged, read-only, locked. No SQL.
#include <QString>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>

#include "text/ui_text.hpp"

namespace ulel::app {

/// The translation context of the storage service's messages.
inline constexpr const char* kStorageContext = "ulel::storage";

class StorageError : public std::runtime_error {
 public:
  /// `code` a stable dotted name ("storage.missing"); `source` marked
  /// QT_TRANSLATE_NOOP("ulel::storage", …); `args` fill %1, %2, ….
  StorageError(std::string code, const char* source, std::initializer_list<UiText> args = {})
      : std::runtime_error(UiText(kStorageContext, source, args).english().toStdString()),
        code_(std::move(code)),
        message_(kStorageContext, source, args) {}
  [[nodiscard]] const std::string& code() const noexcept { return code_; }
  [[nodiscard]] const UiText& message() const noexcept { return message_; }
  /// The message in the user's language.
  [[nodiscard]] QString text() const { return message_.translated(); }

 private:
  std::string code_;
  UiText message_;
};

}  // namespace ulel::app
