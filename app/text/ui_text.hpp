#pragma once
// A user-visible message kept in its source language (English) until a front end shows it.
// Code that refuses an input (the CLI's parsing, access control) throws one; the front end
// translates it where it prints it, so the words are chosen in the user's language and the
// arguments are put in after the translation ("%1" may move in the translated sentence).
#include <QString>
#include <initializer_list>
#include <vector>

namespace ulel::app {

class UiText {
 public:
  UiText() = default;
  /// A translatable message: `source` is a string literal marked for lupdate with
  /// QT_TRANSLATE_NOOP(context, …) under the same `context`; `args` fill %1, %2, … in order.
  UiText(const char* context, const char* source, std::initializer_list<UiText> args = {});
  /// Text shown as it is (a name, a file path, a number already formatted): an argument.
  UiText(const QString& verbatim);  // NOLINT(google-explicit-constructor): arguments convert implicitly

  /// In the language of the installed translators (the source text where none applies).
  [[nodiscard]] QString translated() const;
  /// In the source language, for logs and what().
  [[nodiscard]] QString english() const;
  [[nodiscard]] bool isEmpty() const noexcept { return source_ == nullptr && verbatim_.isEmpty(); }

 private:
  [[nodiscard]] QString compose(bool translate) const;

  const char* context_ = nullptr;
  const char* source_ = nullptr;  // nullptr: verbatim_
  QString verbatim_;
  std::vector<UiText> args_;
};

}  // namespace ulel::app
