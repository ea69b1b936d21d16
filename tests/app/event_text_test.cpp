// The translated text of stored session events: code and parameters become a
// sentence in the user's language (angles in degrees); rows without a code show
// their stored message.
#include "text/event_text.hpp"

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QLocale>
#include <QTranslator>

#include <numbers>

namespace ulel::app {
namespace {

database::StoredEvent jointLimitTrip() {
  database::StoredEvent e;
  e.kind = session::EventKind::SafetyTrip;
  e.code = "safety.joint_limit";
  e.joint = 1;
  e.value = 100.0 * std::numbers::pi / 180.0;  // rad
  e.limit = 95.0 * std::numbers::pi / 180.0;
  e.message = "range-of-motion: safe-stop";
  return e;
}

TEST(EventText, EnglishSentenceWithTheAngleInDegrees) {
  EXPECT_EQ(eventText(jointLimitTrip()).toStdString(), "Range of motion exceeded on the elbow: 100.0° (limit 95.0°)");
  database::StoredEvent spasm;
  spasm.code = "spasm.trip";
  spasm.joint = 0;
  spasm.value = 4.256;
  spasm.limit = 3.0;
  EXPECT_EQ(eventText(spasm).toStdString(), "Spasm on the shoulder: 4.26 N·m (threshold 3.00 N·m)");
  database::StoredEvent refused;
  refused.code = "command.refused";
  refused.command = "resume";
  refused.refusal = "command.not_paused";
  EXPECT_EQ(eventText(refused).toStdString(), "Command refused: resume (the session is not paused)");
}

TEST(EventText, RowsWithoutACodeShowTheirStoredMessage) {
  database::StoredEvent old = jointLimitTrip();
  old.code.clear();
  EXPECT_EQ(eventText(old).toStdString(), "range-of-motion: safe-stop");
}

TEST(EventText, FrenchUnderAFrenchLocale) {
  int argc = 1;
  char name[] = "event_text_test";
  char* argv[] = {name, nullptr};
  QCoreApplication app(argc, argv);
  QTranslator translator;
  ASSERT_TRUE(translator.load(QLocale(QLocale::French, QLocale::France), QStringLiteral("ulel"), QStringLiteral("_"),
                              QStringLiteral(ULEL_QM_DIR)));
  ASSERT_TRUE(QCoreApplication::installTranslator(&translator));
  EXPECT_EQ(eventText(jointLimitTrip()).toStdString(),
            "Amplitude de mouvement dépassée (coude) : 100.0° (limite 95.0°)");
  database::StoredEvent tr;
  tr.code = "transition";
  tr.from_phase = "exercise";
  tr.to_phase = "paused";
  EXPECT_EQ(eventText(tr).toStdString(), "exercice → en pause");
  QCoreApplication::removeTranslator(&translator);
}

}  // namespace
}  // namespace ulel::app
