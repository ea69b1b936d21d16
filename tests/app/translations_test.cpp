// The shipped translations: every Qt Linguist .ts file is well formed and finished (no message
// unfinished, empty or missing a plural form; the same %1/%n placeholders and line breaks as its source),
// every compiled .qm loads under a real English and a real French locale and gives back each message's
// translation (its plural forms too), and `ulel --help` under LANG=en_US.UTF-8 / fr_FR.UTF-8 prints the
// translated text, never raw XML.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLocale>
#include <QRegularExpression>
#include <QSet>
#include <QString>
#include <QStringList>
#include <QTranslator>
#include <QXmlStreamReader>

#include <cstdlib>
#include <initializer_list>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "run_ulel.hpp"

namespace {
using ulel::test::runUlel;

struct TsMessage {
  QString context;
  QString source;
  QString comment;       // the disambiguation, part of the message's key
  bool numerus = false;  // <message numerus="yes">: one translation per plural form
  QStringList forms;     // the <numerusform>s of a numerus message
  QString translation;
  QString translation_type;  // "unfinished", "obsolete", "vanished" or empty (finished)
  qint64 line = 0;           // in the .ts file
};

struct TsFile {
  QString path;
  QString language;  // the <TS language="…"> attribute, e.g. fr_FR
  std::vector<TsMessage> messages;
  QString error;  // XML error, empty if the file parsed
};

TsFile parseTs(const QString& path) {
  TsFile ts;
  ts.path = path;
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    ts.error = QStringLiteral("cannot open");
    return ts;
  }
  QXmlStreamReader xml(&file);
  QString context;
  std::optional<TsMessage> message;
  while (!xml.atEnd()) {
    xml.readNext();
    if (xml.isStartElement()) {
      const auto name = xml.name();
      if (name == QLatin1String("TS")) {
        ts.language = xml.attributes().value(QLatin1String("language")).toString();
      } else if (name == QLatin1String("context")) {
        context.clear();
      } else if (name == QLatin1String("name") && !message) {
        context = xml.readElementText();
      } else if (name == QLatin1String("message")) {
        message = TsMessage{};
        message->context = context;
        message->line = xml.lineNumber();
        message->numerus = xml.attributes().value(QLatin1String("numerus")) == QLatin1String("yes");
      } else if (name == QLatin1String("source") && message) {
        message->source = xml.readElementText();
      } else if (name == QLatin1String("comment") && message) {
        message->comment = xml.readElementText();
      } else if (name == QLatin1String("translation") && message) {
        message->translation_type = xml.attributes().value(QLatin1String("type")).toString();
        if (message->numerus) {
          while (xml.readNextStartElement()) {
            if (xml.name() == QLatin1String("numerusform"))
              message->forms << xml.readElementText();
            else
              xml.skipCurrentElement();
          }
          message->translation = message->forms.join(QString());
        } else {
          message->translation = xml.readElementText(QXmlStreamReader::IncludeChildElements);
        }
      }
    } else if (xml.isEndElement() && xml.name() == QLatin1String("message") && message) {
      ts.messages.push_back(*message);
      message.reset();
    }
  }
  if (xml.hasError()) ts.error = QStringLiteral("line %1: %2").arg(xml.lineNumber()).arg(xml.errorString());
  return ts;
}

/// Every shipped translation source, translations/ulel_*.ts (app/CMakeLists.txt compiles them all).
std::vector<TsFile> shippedTsFiles() {
  std::vector<TsFile> files;
  const QDir dir(QStringLiteral(ULEL_TRANSLATIONS_DIR));
  for (const QString& name : dir.entryList({QStringLiteral("ulel_*.ts")}, QDir::Files, QDir::Name))
    files.push_back(parseTs(dir.filePath(name)));
  return files;
}

constexpr QChar kKeySeparator(0x1f);  // between context and source in a message's key

std::string str(const QString& s) { return s.toStdString(); }

std::string where(const TsFile& ts, const TsMessage& m) {
  return str(QFileInfo(ts.path).fileName()) + ":" + std::to_string(m.line) + " \"" + str(m.source) + "\"";
}

/// Text that must never reach a user: tags of the .ts format, or XML escapes left undecoded.
bool looksLikeTsMarkup(const QString& text) {
  static const QRegularExpression markup(
      QStringLiteral("</?(TS|context|name|message|location|source|translation|comment|numerusform)\\b|"
                     "&(lt|gt|amp|apos|quot);"));
  return markup.match(text).hasMatch();
}

/// The %1, %L2, %n of a text, sorted (a placeholder used twice is listed twice).
QStringList placeholders(const QString& text) {
  static const QRegularExpression arg(QStringLiteral("%L?[0-9]+|%L?n"));
  QStringList found;
  for (auto it = arg.globalMatch(text); it.hasNext();) found << it.next().captured();
  found.sort();
  return found;
}

/// The line breaks a text starts and ends with: a translation keeps the layout of its source
/// (a message printed on a line of its own ends with "\n").
std::pair<qsizetype, qsizetype> outerLineBreaks(const QString& text) {
  qsizetype lead = 0, trail = 0;
  while (lead < text.size() && text[lead] == QLatin1Char('\n')) ++lead;
  while (trail < text.size() - lead && text[text.size() - 1 - trail] == QLatin1Char('\n')) ++trail;
  return {lead, trail};
}

/// How many plural forms Qt expects of a language (the <numerusform>s of a numerus message).
int pluralForms(const QString& language) {
  const QString lang = language.section(QLatin1Char('_'), 0, 0);
  if (lang == QLatin1String("en") || lang == QLatin1String("fr")) return 2;  // singular, plural
  ADD_FAILURE() << "plural forms of " << language.toStdString() << " not known to this test";
  return 0;
}

/// The .ts file whose language is `language` (e.g. "fr_FR"); fails the test if there is none.
const TsFile* tsFor(const std::vector<TsFile>& files, const QString& language) {
  for (const auto& ts : files)
    if (ts.language == language) return &ts;
  ADD_FAILURE() << "no translations/ulel_*.ts has language=\"" << str(language) << "\"";
  return nullptr;
}

/// Sets environment variables for the scope (value nullptr: unset), and puts the old values back.
class ScopedEnv {
 public:
  ScopedEnv(std::initializer_list<std::pair<const char*, const char*>> vars) {
    for (const auto& [name, value] : vars) {
      const char* old = std::getenv(name);
      saved_.push_back({name, old ? std::optional<std::string>(old) : std::nullopt});
      if (value)
        ::setenv(name, value, 1);
      else
        ::unsetenv(name);
    }
  }
  ~ScopedEnv() {
    for (auto it = saved_.rbegin(); it != saved_.rend(); ++it) {
      if (it->second)
        ::setenv(it->first.c_str(), it->second->c_str(), 1);
      else
        ::unsetenv(it->first.c_str());
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::vector<std::pair<std::string, std::optional<std::string>>> saved_;
};

/// Runs `ulel args…` with the messages locale taken from LANG alone.
ulel::test::ProcessResult runUlelWithLang(const char* lang, const std::vector<std::string>& args) {
  const ScopedEnv env{{"LANG", lang}, {"LC_ALL", nullptr}, {"LC_MESSAGES", nullptr}, {"LANGUAGE", nullptr}};
  return runUlel(args);
}

TEST(Translations, EveryTsFileIsWellFormedFinishedAndCoversTheSameMessages) {
  const auto files = shippedTsFiles();
  ASSERT_GE(files.size(), 2U) << "expected at least English and French in " << ULEL_TRANSLATIONS_DIR;
  std::optional<QSet<QString>> reference_keys;
  QString reference_name;
  for (const auto& ts : files) {
    SCOPED_TRACE(str(ts.path));
    ASSERT_TRUE(ts.error.isEmpty()) << str(ts.error);
    // ulel_fr.ts holds language fr_FR: the file name is what QTranslator::load(QLocale, …) looks for.
    const QString suffix = QFileInfo(ts.path).completeBaseName().section(QLatin1Char('_'), 1);
    EXPECT_TRUE(ts.language == suffix || ts.language.startsWith(suffix + QLatin1Char('_')))
        << "language=\"" << str(ts.language) << "\" does not match the file name";
    EXPECT_FALSE(ts.messages.empty());
    QSet<QString> keys;
    for (const auto& m : ts.messages) {
      EXPECT_FALSE(m.source.trimmed().isEmpty()) << where(ts, m);
      EXPECT_FALSE(m.translation.trimmed().isEmpty()) << where(ts, m) << ": empty translation";
      EXPECT_TRUE(m.translation_type.isEmpty()) << where(ts, m) << ": type=\"" << str(m.translation_type) << "\"";
      EXPECT_FALSE(looksLikeTsMarkup(m.source)) << where(ts, m) << ": source holds .ts markup";
      EXPECT_FALSE(looksLikeTsMarkup(m.translation))
          << where(ts, m) << ": translation holds .ts markup: " << str(m.translation);
      // A plural message: every form of the language, each one complete; otherwise the one translation.
      const QStringList texts = m.numerus ? m.forms : QStringList{m.translation};
      if (m.numerus) {
        EXPECT_TRUE(m.source.contains(QLatin1String("%n"))) << where(ts, m) << ": numerus without %n";
        EXPECT_EQ(m.forms.size(), pluralForms(ts.language)) << where(ts, m) << ": plural forms";
      }
      for (const QString& text : texts) {
        EXPECT_FALSE(text.trimmed().isEmpty()) << where(ts, m) << ": empty plural form";
        EXPECT_EQ(placeholders(m.source), placeholders(text)) << where(ts, m) << " -> " << str(text);
        EXPECT_EQ(outerLineBreaks(m.source), outerLineBreaks(text))
            << where(ts, m) << ": line breaks differ from the source's: " << str(text);
      }
      const QString key = m.context + kKeySeparator + m.source + kKeySeparator + m.comment;
      EXPECT_FALSE(keys.contains(key)) << where(ts, m) << ": message twice";
      keys.insert(key);
    }
    if (!reference_keys) {
      reference_keys = keys;
      reference_name = ts.path;
    } else {
      for (const auto& k : *reference_keys - keys)
        ADD_FAILURE() << "missing a message that " << str(reference_name)
                      << " has: " << str(k.section(kKeySeparator, 1));
      for (const auto& k : keys - *reference_keys)
        ADD_FAILURE() << "has a message that " << str(reference_name) << " lacks: " << str(k.section(kKeySeparator, 1));
    }
  }
}

TEST(Translations, EveryShippedQmLoadsUnderItsLocaleAndGivesEachTranslation) {
  const auto files = shippedTsFiles();
  const QDir qm_dir(QStringLiteral(ULEL_QM_DIR));
  // One compiled .qm per .ts, and nothing else shipped.
  QStringList expected_qm;
  for (const auto& ts : files) expected_qm << QFileInfo(ts.path).completeBaseName() + QStringLiteral(".qm");
  expected_qm.sort();
  EXPECT_EQ(qm_dir.entryList({QStringLiteral("ulel_*.qm")}, QDir::Files, QDir::Name), expected_qm)
      << "in " << ULEL_QM_DIR;

  // A real English and a real French locale, chosen explicitly (no system locale needed).
  const QLocale english(QLocale::English, QLocale::UnitedStates);
  const QLocale french(QLocale::French, QLocale::France);
  for (const QLocale& locale : {english, french}) {
    SCOPED_TRACE(str(locale.name()));
    const TsFile* ts = tsFor(files, locale.name());
    if (!ts) continue;
    QTranslator translator;
    ASSERT_TRUE(translator.load(locale, QStringLiteral("ulel"), QStringLiteral("_"), qm_dir.path()))
        << "no .qm for " << str(locale.name()) << " in " << ULEL_QM_DIR;
    EXPECT_EQ(QFileInfo(translator.filePath()).fileName(), QFileInfo(ts->path).completeBaseName() + ".qm");
    EXPECT_EQ(translator.language(), locale.name());
    for (const auto& m : ts->messages) {
      const QByteArray context = m.context.toUtf8(), source = m.source.toUtf8(), comment = m.comment.toUtf8();
      const char* disambiguation = m.comment.isEmpty() ? nullptr : comment.constData();
      if (m.numerus) {  // one and two are a singular and a plural in English and French
        ASSERT_EQ(m.forms.size(), 2) << where(*ts, m);
        EXPECT_EQ(str(translator.translate(context.constData(), source.constData(), disambiguation, 1)),
                  str(m.forms[0]))
            << where(*ts, m);
        EXPECT_EQ(str(translator.translate(context.constData(), source.constData(), disambiguation, 2)),
                  str(m.forms[1]))
            << where(*ts, m);
        continue;
      }
      const QString got = translator.translate(context.constData(), source.constData(), disambiguation);
      EXPECT_EQ(str(got), str(m.translation)) << where(*ts, m);
    }
    // Every message that any language translates is translated in this one too, and not into markup.
    for (const auto& other : files) {
      for (const auto& m : other.messages) {
        const QByteArray comment = m.comment.toUtf8();
        const QString got =
            translator.translate(m.context.toUtf8().constData(), m.source.toUtf8().constData(),
                                 m.comment.isEmpty() ? nullptr : comment.constData(), m.numerus ? 2 : -1);
        EXPECT_FALSE(got.isEmpty()) << "no translation for " << where(other, m);
        EXPECT_FALSE(looksLikeTsMarkup(got)) << "translation of " << where(other, m) << " is markup: " << str(got);
      }
    }
  }
  // A regional variant without its own file falls back to the language's (fr_CA -> ulel_fr.qm).
  QTranslator canadian;
  ASSERT_TRUE(canadian.load(QLocale(QLocale::French, QLocale::Canada), QStringLiteral("ulel"), QStringLiteral("_"),
                            qm_dir.path()));
  EXPECT_EQ(QFileInfo(canadian.filePath()).fileName(), QStringLiteral("ulel_fr.qm"));
}

TEST(Translations, HelpFollowsLangWithTheTranslatedTextAndNoMarkup) {
  const auto files = shippedTsFiles();
  const auto untranslated = runUlelWithLang("C.UTF-8", {"--help"});
  ASSERT_EQ(untranslated.exit_code, 0) << untranslated.err;
  EXPECT_NE(untranslated.out.find("Usage: ulel <command> [options]"), std::string::npos) << untranslated.out;

  const auto english = runUlelWithLang("en_US.UTF-8", {"--help"});
  ASSERT_EQ(english.exit_code, 0) << english.err;
  // English is the source language: the English translation must print exactly the source text.
  EXPECT_EQ(english.out, untranslated.out);

  const auto french = runUlelWithLang("fr_FR.UTF-8", {"--help"});
  ASSERT_EQ(french.exit_code, 0) << french.err;
  EXPECT_NE(french.out.find("Utilisation : ulel <commande> [options]"), std::string::npos) << french.out;
  EXPECT_NE(french.out.find("Commandes :"), std::string::npos) << french.out;
  EXPECT_EQ(french.out.find("Usage:"), std::string::npos) << french.out;

  for (const auto& [lang, language, help] :
       {std::tuple{"en_US.UTF-8", "en_US", english.out}, std::tuple{"fr_FR.UTF-8", "fr_FR", french.out}}) {
    SCOPED_TRACE(lang);
    EXPECT_FALSE(looksLikeTsMarkup(QString::fromStdString(help))) << help;
    const TsFile* ts = tsFor(files, QString::fromLatin1(language));
    if (!ts) continue;
    const auto unknown = runUlelWithLang(lang, {"frobnicate"});
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_FALSE(looksLikeTsMarkup(QString::fromStdString(unknown.err))) << unknown.err;
    // Every message of the command line's top level is either in --help or in the unknown-command error.
    for (const auto& m : ts->messages) {
      if (m.context != QLatin1String("ulel")) continue;
      if (m.source.contains(QLatin1String("%1"))) {
        const std::string expected = str(m.translation.arg(QStringLiteral("frobnicate")));
        EXPECT_NE(unknown.err.find(expected), std::string::npos) << where(*ts, m) << "\n" << unknown.err;
      } else {
        EXPECT_NE(help.find(str(m.translation)), std::string::npos) << where(*ts, m) << "\n" << help;
      }
    }
  }
}

}  // namespace
