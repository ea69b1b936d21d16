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

database::StoredEvent driveFaultTrip() {
  database::StoredEvent e;
  e.kind = session::EventKind::SafetyTrip;
  e.code = "safety.backend_health";
  e.joint = 2;
  e.value = static_cast<double>(0x2310);  // the drive's error code
  e.message = "backend-health: safe-stop (drive fault 0x2310, fault)";
  return e;
}

TEST(EventText, ADriveFaultNamesTheJointAndTheErrorCodeInHex) {
  EXPECT_EQ(eventText(driveFaultTrip()).toStdString(), "Drive fault on the wrist (error code 0x2310): safe stop");
  database::StoredEvent small = driveFaultTrip();
  small.value = static_cast<double>(0x00AB);
  EXPECT_EQ(eventText(small).toStdString(), "Drive fault on the wrist (error code 0x00AB): safe stop");
  database::StoredEvent brake;
  brake.code = "safety.brake_not_released";
  brake.joint = 0;
  brake.value = 0.25;
  EXPECT_EQ(eventText(brake).toStdString(),
            "Brake of the shoulder not released after 0.25 s: no torque applied, session stopped");
  brake.code = "safety.brake_not_engaged";
  EXPECT_EQ(eventText(brake).toStdString(),
            "Brake of the shoulder not engaged 0.25 s after the end: drives disabled anyway");
  database::StoredEvent bus = driveFaultTrip();  // not one joint's drive: the stored message
  bus.joint = -1;
  EXPECT_EQ(eventText(bus).toStdString(), bus.message);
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
  EXPECT_EQ(eventText(driveFaultTrip()).toStdString(),
            "Défaut du variateur (poignet, code d'erreur 0x2310) : arrêt de sécurité");
  database::StoredEvent brake;
  brake.code = "safety.brake_not_released";
  brake.joint = 1;
  brake.value = 0.25;
  EXPECT_EQ(eventText(brake).toStdString(),
            "Frein non desserré (coude) après 0.25 s : aucun couple appliqué, séance arrêtée");
  QCoreApplication::removeTranslator(&translator);
}

}  // namespace
}  // namespace ulel::app
