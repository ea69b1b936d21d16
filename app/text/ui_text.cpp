#include "text/ui_text.hpp"

#include <QCoreApplication>
#include <QStringList>

namespace ulel::app {

UiText::UiText(const char* context, const char* source, std::initializer_list<UiText> args)
    : context_(context), source_(source), args_(args) {}

UiText::UiText(const QString& verbatim) : verbatim_(verbatim) {}

QString UiText::translated() const { return compose(true); }

QString UiText::english() const { return compose(false); }

QString UiText::compose(bool translate) const {
  if (source_ == nullptr) return verbatim_;
  QString text = translate ? QCoreApplication::translate(context_, source_) : QString::fromUtf8(source_);
  QStringList args;
  for (const UiText& a : args_) args << (translate ? a.translated() : a.english());
  if (args.isEmpty()) return text;
  // One pass over the text, as QString::arg(a, b, …) does: an argument's own "%1" stays as it is.
  QString out;
  out.reserve(text.size());
  for (qsizetype i = 0; i < text.size(); ++i) {
    if (text[i] == QLatin1Char('%') && i + 1 < text.size() && text[i + 1].isDigit()) {
      qsizetype end = i + 1;
      int number = 0;
      while (end < text.size() && text[end].isDigit() && number < 100) number = number * 10 + text[end++].digitValue();
      if (number >= 1 && number <= args.size()) {
        out += args[number - 1];
        i = end - 1;
        continue;
      }
    }
    out += text[i];
  }
  return out;
}

}  // namespace ulel::app
