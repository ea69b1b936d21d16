// UiText and the errors that carry one: English in what() (logs), the user's language where the
// front end prints it, the arguments put in after the translation in one pass.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QLocale>
#include <QTranslator>
#include <memory>

#include "access/access_control.hpp"
#include "cli/cli_support.hpp"
#include "text/ui_text.hpp"

namespace {
using ulel::app::AccessError;
using ulel::app::UiText;
using ulel::app::UsageError;

TEST(UiText, FillsEachPlaceholderOnceAndLeavesAnArgumentsOwnPercentSigns) {
  const UiText t("ulel::cli", "--%1 expects a number, got '%2'", {QStringLiteral("height"), QStringLiteral("%1 %2")});
  EXPECT_EQ(t.english().toStdString(), "--height expects a number, got '%1 %2'");
  // Without a translator the translation is the source.
  EXPECT_EQ(t.translated(), t.english());
  EXPECT_EQ(UiText(QStringLiteral("as it is %1")).english().toStdString(), "as it is %1");
  EXPECT_TRUE(UiText().isEmpty());
}

class UiTextInFrench : public ::testing::Test {
 protected:
  void SetUp() override {
    app_ = std::make_unique<QCoreApplication>(argc_, argv_);
    ASSERT_TRUE(translator_.load(QStringLiteral(ULEL_QM_DIR) + QStringLiteral("/ulel_fr.qm")));
    QCoreApplication::installTranslator(&translator_);
  }
  void TearDown() override {
    QCoreApplication::removeTranslator(&translator_);
    app_.reset();
  }

 private:
  int argc_ = 1;
  char name_[5] = "test";
  char* argv_[2] = {name_, nullptr};
  std::unique_ptr<QCoreApplication> app_;
  QTranslator translator_;
};

TEST_F(UiTextInFrench, AUsageErrorIsEnglishInWhatAndFrenchInText) {
  const UsageError e(QT_TRANSLATE_NOOP("ulel::cli", "--%1 expects a number, got '%2'"),
                     {QStringLiteral("height"), QStringLiteral("grand")});
  EXPECT_STREQ(e.what(), "--height expects a number, got 'grand'");
  EXPECT_EQ(e.text().toStdString(), "--height attend un nombre, reçu « grand »");
  EXPECT_EQ(e.cause(), nullptr);
}

TEST_F(UiTextInFrench, ANestedTextIsTranslatedToo) {
  const UiText usage("ulel::cli", "usage: ulel audit list|export|verify [options]");
  const UiText t("ulel::cli", "unknown %1 command '%2'; %3", {QStringLiteral("audit"), QStringLiteral("x"), usage});
  EXPECT_EQ(t.translated().toStdString(),
            "commande audit inconnue « x » ; utilisation : ulel audit list|export|verify [options]");
  EXPECT_EQ(t.english().toStdString(), "unknown audit command 'x'; usage: ulel audit list|export|verify [options]");
}

TEST_F(UiTextInFrench, AccessErrorsAreTranslatedWhereTheyAreShown) {
  const ulel::app::AuthenticationFailed failed;
  EXPECT_STREQ(failed.what(), ulel::app::kLoginFailedMessage);
  EXPECT_EQ(failed.text().toStdString(),
            "échec de la connexion : nom d'utilisateur ou mot de passe erroné, ou compte désactivé ou verrouillé");
  const AccessError denied(QT_TRANSLATE_NOOP("AccessControl", "permission denied: %1"),
                           {UiText("AccessControl", "the account is disabled")});
  EXPECT_STREQ(denied.what(), "permission denied: the account is disabled");
  EXPECT_EQ(denied.text().toStdString(), "permission refusée : le compte est désactivé");
}

}  // namespace
