// Coded errors in the user's language: every code the lower layers throw has a finished French
// translation keyed on the code (the English text is the error's what(), written once); the front end renders angles in
// degrees, numbers in the locale's format and joints by their translated names; the CLI prints the French text under a
// French LANG.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QFile>
#include <QLocale>
#include <QSet>
#include <QTranslator>
#include <QXmlStreamReader>
#include <memory>
#include <string>

#include "cli_fixture.hpp"
#include "text/error_text.hpp"
#include "ulel/angles.hpp"
#include "ulel/database/error.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/protocols/protocol_error.hpp"
#include "ulel/protocols/validation.hpp"

namespace {
using ::testing::HasSubstr;
using namespace ulel;

/// Sources of the finished translations of `context` in a .ts file.
QSet<QString> finishedSources(const QString& path, const QString& context) {
  QFile file(path);
  EXPECT_TRUE(file.open(QIODevice::ReadOnly)) << path.toStdString();
  QXmlStreamReader xml(&file);
  QSet<QString> found;
  QString current_context, source, translation;
  bool unfinished = false;
  while (!xml.atEnd()) {
    xml.readNext();
    if (xml.isStartElement() && xml.name() == QLatin1String("name")) current_context = xml.readElementText();
    if (xml.isStartElement() && xml.name() == QLatin1String("source")) source = xml.readElementText();
    if (xml.isStartElement() && xml.name() == QLatin1String("translation")) {
      unfinished = !xml.attributes().value(QLatin1String("type")).isEmpty();
      translation = xml.readElementText(QXmlStreamReader::IncludeChildElements);  // numerus forms too
      if (current_context == context && !unfinished && !translation.trimmed().isEmpty() && translation != source)
        found.insert(source);
    }
  }
  EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
  return found;
}

TEST(ErrorText, EveryCodeHasOneFinishedFrenchTranslationKeyedOnTheCode) {
  const QSet<QString> french =
      finishedSources(QStringLiteral(ULEL_TRANSLATIONS_DIR) + QStringLiteral("/ulel_fr.ts"), QStringLiteral("error"));
  QSet<QString> codes;
  for (const char* code : app::errorCodes()) {
    EXPECT_FALSE(codes.contains(QString::fromLatin1(code))) << code << " twice";
    codes.insert(QString::fromLatin1(code));
    // The translation keys on the code: the English text is the error's own what(), written once.
    EXPECT_TRUE(french.contains(QString::fromLatin1(code))) << code << ": no finished French translation";
  }
  // The codes the tests of the lower layers pin down are all there.
  for (const char* code : {"protocol.refused", "protocol.range.below_device_limit", "protocol.speed.above_clinical_cap",
                           "protocol.file.unknown_field", "protocol.file.too_large", "database.not_found.patient",
                           "database.not_found.patient_identifier", "database.schema.newer",
                           "database.foreign.application_id", "patient.height.out_of_range",
                           "patient.range.min_not_below_max", "device_config.unknown_field", "device_config.invalid"})
    EXPECT_TRUE(codes.contains(QString::fromLatin1(code))) << code;
}

class ErrorTextInFrench : public ::testing::Test {
 protected:
  void SetUp() override {
    app_ = std::make_unique<QCoreApplication>(argc_, argv_);
    ASSERT_TRUE(translator_.load(QStringLiteral(ULEL_QM_DIR) + QStringLiteral("/ulel_fr.qm")));
    QCoreApplication::installTranslator(&translator_);
    QLocale::setDefault(QLocale(QLocale::French, QLocale::France));
  }
  void TearDown() override {
    QCoreApplication::removeTranslator(&translator_);
    QLocale::setDefault(QLocale::c());
    app_.reset();
  }

 private:
  int argc_ = 1;
  char name_[5] = "test";
  char* argv_[2] = {name_, nullptr};
  std::unique_ptr<QCoreApplication> app_;
  QTranslator translator_;
};

protocols::ProtocolError elbowFrom6Degrees() {
  protocols::Prescription p;
  p.id = "coude-6";
  p.name = "Elbow";
  protocols::JointMotion m;
  m.min_rad = degToRad(6.0);
  m.max_rad = degToRad(80.0);
  m.period_s = 8.0;
  p.joints[1] = m;
  p.rest_pose_rad = Vec3(degToRad(10.0), degToRad(45.0), 0.0);
  try {
    protocols::validateOrThrow(p, model::defaultDeviceConfig());
  } catch (const protocols::ProtocolError& e) {
    return e;
  }
  throw std::runtime_error("accepted");
}

TEST_F(ErrorTextInFrench, ARefusedProtocolShowsEachProblemInDegreesWithTheJointsFrenchName) {
  EXPECT_EQ(app::errorText(elbowFrom6Degrees()).toStdString(),
            "protocole « coude-6 » refusé : coude : le minimum 6,0° est sous la limite de l'appareil 15,0° "
            "(10,0° + 5,0° de marge)");
}

TEST_F(ErrorTextInFrench, LookupsAndTheDatabaseVersionAreTranslatedWithTheirParameters) {
  const database::NotFoundError missing("database.not_found.patient_identifier", {{"identifier", std::string("P-404")}},
                                        "no patient with identifier 'P-404'");
  EXPECT_EQ(app::errorText(missing).toStdString(), "aucun patient d'identifiant « P-404 »");
  const database::SchemaVersionError newer(
      "database.schema.newer",
      {{"path", std::string("/x/c.db")}, {"version", std::int64_t{9}}, {"supported", std::int64_t{6}}}, "english");
  EXPECT_THAT(app::errorText(newer).toStdString(),
              HasSubstr("« /x/c.db » a la version de schéma 9, plus récente que la version 6"));
}

TEST(ErrorTextInEnglish, IsTheErrorsOwnSentence) {
  const protocols::ProtocolError e = elbowFrom6Degrees();
  EXPECT_EQ(app::errorText(e).toStdString(), e.what());
}

class CliErrorLanguage : public ulel::test::CliFixture {
 protected:
  ulel::test::ProcessResult addUnder(const char* lang) const {
    ulel::test::RunOptions o;
    o.environment = {{"LANG", lang}, {"LC_ALL", lang}, {"LC_MESSAGES", lang}, {"LANGUAGE", ""}};
    return ulel::test::runUlel(
        {"protocol", "add", "--db", db_, "--id", "e6", "--name", "E6", "--joint", "elbow:6:80:8"}, o);
  }
};

TEST_F(CliErrorLanguage, ARefusedProtocolIsPrintedInFrenchUnderAFrenchLang) {
  const auto fr = addUnder("fr_FR.UTF-8");
  EXPECT_EQ(fr.exit_code, 2) << fr.err;
  EXPECT_THAT(fr.err, HasSubstr("protocole « e6 » refusé : coude : le minimum 6,0° est sous la limite de l'appareil "
                                "15,0° (10,0° + 5,0° de marge)"));
  const auto en = addUnder("en_US.UTF-8");
  EXPECT_EQ(en.exit_code, 2) << en.err;
  EXPECT_THAT(en.err, HasSubstr("elbow: minimum 6.0° is below the device limit 15.0° (10.0° + 5.0° margin)"));
}

}  // namespace
