// Stable tokens (session status and phase, sex, side, spasm sensitivity, role, controller and
// observer names) are shown by their translated display names: under the real French .qm the
// protocol editor and the text helpers show French, the stored tokens stay as they are, and every
// name of the core's controller and observer tables has a display name.
#include <QComboBox>

#include "gui/protocols/protocol_editor.hpp"
#include "gui/protocols/protocols_page.hpp"
#include "gui_fixture.hpp"
#include "text/enum_text.hpp"
#include "ulel/control/controller_kind.hpp"
#include "ulel/observe/observer_kind.hpp"

namespace ulel::app::testing {
namespace {

class DisplayNamesTest : public GuiTest {
 protected:
  void SetUp() override {
    GuiTest::SetUp();
    station_->logIn(Actor::setupMode());
  }
  void TearDown() override {
    setLanguage(QStringLiteral("en"));
    GuiTest::TearDown();
  }
  void setLanguage(const QString& language) {
    StationSettings s = station_->settings();
    s.language = language;
    station_->setSettings(s);
    station_->applyLanguage();
    QCoreApplication::processEvents();
  }
  [[nodiscard]] static QString itemFor(QComboBox* c, const char* token) {
    const int i = c->findData(QString::fromLatin1(token));
    EXPECT_GE(i, 0) << token;
    return i < 0 ? QString() : c->itemText(i);
  }
};

TEST_F(DisplayNamesTest, EveryControllerAndObserverOfTheCoreTablesHasADisplayName) {
  for (const auto& c : control::kControllers) {
    EXPECT_FALSE(controllerDescription(c.name).isEmpty()) << c.name;
    EXPECT_NE(controllerTitle(c.name), QString::fromLatin1(c.name.data(), static_cast<qsizetype>(c.name.size())))
        << c.name << " shown as its token";
  }
  for (const auto& o : observe::kObservers) {
    EXPECT_FALSE(observerDescription(o.name).isEmpty()) << o.name;
    EXPECT_NE(observerTitle(o.name), QString::fromLatin1(o.name.data(), static_cast<qsizetype>(o.name.size())))
        << o.name << " shown as its token";
  }
  EXPECT_EQ(controllerTitle("not-a-controller"), QStringLiteral("not-a-controller"));  // shown as it is
}

TEST_F(DisplayNamesTest, TheProtocolEditorShowsFrenchControllerAndObserverNamesAndKeepsTheTokens) {
  ProtocolsPage* page = nullptr;
  for (StationPage* p : window_->pages())
    if (auto* pp = qobject_cast<ProtocolsPage*>(p)) page = pp;
  ASSERT_NE(page, nullptr);
  ASSERT_TRUE(window_->showPage(page));
  auto* controller = window_->findChild<QComboBox*>(QStringLiteral("protocolController"));
  auto* observer = window_->findChild<QComboBox*>(QStringLiteral("protocolObserver"));
  auto* mode = window_->findChild<QComboBox*>(QStringLiteral("protocolMode"));
  ASSERT_NE(controller, nullptr);
  ASSERT_NE(observer, nullptr);
  EXPECT_EQ(itemFor(observer, "none"), QStringLiteral("No observer"));
  setLanguage(QStringLiteral("fr"));
  EXPECT_EQ(itemFor(observer, "none"), QStringLiteral("Aucun observateur"));
  EXPECT_EQ(itemFor(observer, "smo"), QStringLiteral("SMO (thèse)"));
  EXPECT_EQ(itemFor(controller, "adaptive"), QStringLiteral("Adaptative"));
  EXPECT_EQ(itemFor(controller, "aitsmc"), QStringLiteral("AITSMC"));
  const int pd = controller->findData(QStringLiteral("pd"));
  EXPECT_TRUE(
      controller->itemData(pd, Qt::ToolTipRole).toString().contains(QStringLiteral("compensation de la gravité")))
      << controller->itemData(pd, Qt::ToolTipRole).toString().toStdString();
  EXPECT_EQ(mode->itemText(0), QStringLiteral("séquentiel"));
  // What the editor makes still holds the stable names.
  page->editor()->setPrescription([] {
    protocols::Prescription p;
    p.controller = "adaptive";
    p.observer = "smo";
    return p;
  }());
  EXPECT_EQ(controller->currentText(), QStringLiteral("Adaptative"));
  EXPECT_EQ(page->editor()->prescription().controller, "adaptive");
  EXPECT_EQ(page->editor()->prescription().observer, "smo");
}

TEST_F(DisplayNamesTest, StatusPhaseSexSideSensitivityAndRoleReadInFrench) {
  EXPECT_EQ(sessionStatusText(session::SessionStatus::Stopped), QStringLiteral("stopped"));
  setLanguage(QStringLiteral("fr"));
  EXPECT_EQ(sessionStatusText(session::SessionStatus::Completed), QStringLiteral("terminée"));
  EXPECT_EQ(sessionStatusText(session::SessionStatus::Stopped), QStringLiteral("arrêtée"));
  EXPECT_EQ(sessionStatusText(session::SessionStatus::Faulted), QStringLiteral("en défaut"));
  EXPECT_EQ(sessionStatusText(session::SessionStatus::Interrupted), QStringLiteral("interrompue"));
  EXPECT_EQ(phaseText(session::Phase::RampIn), QStringLiteral("rampe d’entrée"));
  EXPECT_EQ(phaseText(session::Phase::Exercise), QStringLiteral("exercice"));
  EXPECT_EQ(sexText(database::Sex::Female), QStringLiteral("féminin"));
  EXPECT_EQ(affectedSideText(database::AffectedSide::Left), QStringLiteral("gauche"));
  EXPECT_EQ(spasmSensitivityText(session::SpasmSensitivity::High), QStringLiteral("élevée"));
  EXPECT_EQ(roleText(database::Role::Admin), QStringLiteral("administrateur"));
  EXPECT_EQ(auditProblemText(database::AuditProblemKind::EditedRow), QStringLiteral("modification"));
  // The stored tokens do not change with the language.
  EXPECT_STREQ(session::toString(session::SessionStatus::Completed), "completed");
  EXPECT_STREQ(database::toText(database::Sex::Female), "female");
}

}  // namespace
}  // namespace ulel::app::testing
