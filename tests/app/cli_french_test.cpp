// The command line in the user's language, as a therapist runs it: under LANG=fr_FR.UTF-8 the help
// (ulel's texts and Qt's own headings), the refusals (the CLI's own, access control's, the lower
// layers' coded errors) and the human-readable output are French, with numbers and dates in the
// French style; the exit codes and the machine output (JSON) are the same as in English. Under the
// C locale the English text is exactly what it was. The machine has no fr_FR glibc locale: Qt
// takes the language from LANG itself.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_fixture.hpp"

namespace {
using ulel::test::CliFixture;
using ulel::test::ProcessResult;
using ulel::test::RunOptions;

/// The locale variables all set to `lang` or emptied, so LANG alone decides.
RunOptions withLang(const std::string& lang) {
  RunOptions o;
  o.environment = {{"LANG", lang}, {"LC_ALL", ""}, {"LC_MESSAGES", ""}, {"LANGUAGE", ""}};
  return o;
}

class CliFrench : public CliFixture {
 protected:
  /// `ulel <command> <verb> --db <db> args...` under LANG=lang.
  ProcessResult ulelIn(const std::string& lang, std::vector<std::string> args) const {
    const std::size_t at = args.size() > 1 && args[0] != "report" ? 2 : 1;
    args.insert(args.begin() + static_cast<std::ptrdiff_t>(at), {"--db", db_});
    return ulel::test::runUlel(args, withLang(lang));
  }
  static bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
};

TEST_F(CliFrench, HelpOfASubcommandIsFrenchWithQtsOwnHeadingsTranslated) {
  const auto fr = ulel::test::runUlel({"patient", "list", "--help"}, withLang("fr_FR.UTF-8"));
  ASSERT_EQ(fr.exit_code, 0) << fr.err;
  EXPECT_TRUE(has(fr.out, "Utilisation : ulel patient list [options]")) << fr.out;
  EXPECT_TRUE(has(fr.out, "Options :")) << fr.out;
  EXPECT_TRUE(has(fr.out, "Affiche l'aide sur les options de la ligne de commande.")) << fr.out;
  EXPECT_TRUE(has(fr.out, "Liste les patients (les patients archivés seulement avec --archived ou --all)")) << fr.out;
  EXPECT_TRUE(has(fr.out, "Liste uniquement les patients archivés.")) << fr.out;
  EXPECT_TRUE(has(fr.out, "Se connecter avec ce compte")) << fr.out;
  for (const char* english : {"Usage:", "Options:", "Displays help", "List the patients", "Log in as"})
    EXPECT_FALSE(has(fr.out, english)) << english << " in\n" << fr.out;
  // The option names stay what the user types.
  EXPECT_TRUE(has(fr.out, "--archived")) << fr.out;

  const auto c = ulel::test::runUlel({"patient", "list", "--help"}, withLang("C.UTF-8"));
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_TRUE(has(c.out, "Usage: ulel patient list [options]")) << c.out;
  EXPECT_TRUE(has(c.out, "List the archived patients only.")) << c.out;
  EXPECT_TRUE(has(c.out, "Displays help on commandline options.")) << c.out;
}

TEST_F(CliFrench, AnUnknownPatientIsRefusedInFrenchWithExitCode2) {
  addPatient("P-1");
  const auto fr = ulelIn("fr_FR.UTF-8", {"patient", "show", "--id", "NOBODY"});
  EXPECT_EQ(fr.exit_code, 2);
  EXPECT_TRUE(fr.out.empty()) << fr.out;
  EXPECT_TRUE(has(fr.err, "ulel patient: ")) << fr.err;
  EXPECT_TRUE(has(fr.err, "NOBODY")) << fr.err;
  EXPECT_FALSE(has(fr.err, "not found")) << fr.err;
  EXPECT_FALSE(has(fr.err, "no patient")) << fr.err;

  const auto en = ulelIn("C.UTF-8", {"patient", "show", "--id", "NOBODY"});
  EXPECT_EQ(en.exit_code, 2);
  EXPECT_NE(en.err, fr.err);
  EXPECT_TRUE(has(en.err, "NOBODY")) << en.err;
}

TEST_F(CliFrench, TheCommandLinesOwnRefusalsAreFrenchWithTheirArgumentsPutInAfterTranslation) {
  addPatient("P-1");
  // A refusal of the command line itself: its message is translated where main() prints it.
  const auto missing = ulelIn("fr_FR.UTF-8", {"patient", "add", "--name", "Jeanne Martin"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err, "ulel patient: --id est obligatoire\n");
  const auto missing_en = ulelIn("C.UTF-8", {"patient", "add", "--name", "Jeanne Martin"});
  EXPECT_EQ(missing_en.exit_code, 2);
  EXPECT_EQ(missing_en.err, "ulel patient: --id is required\n");

  // Arguments in a translated sentence: the value the user gave, quoted the French way.
  const auto number = ulelIn("fr_FR.UTF-8", {"patient", "add", "--id", "P-2", "--name", "X", "--height", "grand"});
  EXPECT_EQ(number.exit_code, 2);
  EXPECT_EQ(number.err, "ulel patient: --height attend un nombre, reçu « grand »\n");

  // An unknown verb: the nested usage line is translated too.
  const auto verb = ulel::test::runUlel({"patient", "frobnicate"}, withLang("fr_FR.UTF-8"));
  EXPECT_EQ(verb.exit_code, 2);
  EXPECT_TRUE(has(verb.err, "commande patient inconnue « frobnicate » ; utilisation : ulel patient")) << verb.err;

  // Qt's own parse error, with ulel's hint around it.
  const auto option = ulel::test::runUlel({"patient", "list", "--bogus"}, withLang("fr_FR.UTF-8"));
  EXPECT_EQ(option.exit_code, 2);
  EXPECT_EQ(option.err, "ulel patient: Option inconnue « bogus ». (voir « ulel patient list --help »)\n");
  // Nothing was written by any of them.
  const auto list = ulelIn("C.UTF-8", {"patient", "list", "--json"});
  ASSERT_EQ(list.exit_code, 0) << list.err;
  EXPECT_EQ(nlohmann::json::parse(list.out).size(), 1U);
}

TEST_F(CliFrench, PatientShowNamesSexSideAndSensitivityInFrenchAndJsonKeepsTheTokens) {
  const auto added = ulelIn("fr_FR.UTF-8", {"patient", "add", "--id", "P-2", "--name", "Louise Bernard", "--sex",
                                            "female", "--side", "left", "--spasm-sensitivity", "high"});
  ASSERT_EQ(added.exit_code, 0) << added.err;
  const auto fr = ulelIn("fr_FR.UTF-8", {"patient", "show", "--id", "P-2"});
  ASSERT_EQ(fr.exit_code, 0) << fr.err;
  EXPECT_TRUE(has(fr.out, "féminin\n")) << fr.out;
  EXPECT_TRUE(has(fr.out, "gauche\n")) << fr.out;
  EXPECT_TRUE(has(fr.out, "élevée (")) << fr.out;
  for (const char* english : {"female", " left\n", "high ("}) EXPECT_FALSE(has(fr.out, english)) << english << fr.out;
  const auto c = ulelIn("C.UTF-8", {"patient", "show", "--id", "P-2"});
  EXPECT_TRUE(has(c.out, "  sex           female\n")) << c.out;
  const auto json = nlohmann::json::parse(ulelIn("fr_FR.UTF-8", {"patient", "show", "--id", "P-2", "--json"}).out);
  EXPECT_EQ(json["sex"], "female");
  EXPECT_EQ(json["affected_side"], "left");
  EXPECT_EQ(json["spasm_sensitivity"], "high");
}

TEST_F(CliFrench, AccessControlRefusesInFrench) {
  addPatient("P-1");  // a database without accounts: a --user is refused
  const auto r = ulelIn("fr_FR.UTF-8", {"patient", "list", "--user", "alice"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "cette base de données n'a pas encore de compte")) << r.err;
  const auto en = ulelIn("C.UTF-8", {"patient", "list", "--user", "alice"});
  EXPECT_EQ(en.exit_code, 2);
  EXPECT_TRUE(has(en.err, "this database has no accounts yet")) << en.err;
}

TEST_F(CliFrench, HumanReadableOutputFollowsTheLocaleAndJsonDoesNot) {
  const auto added =
      ulelIn("fr_FR.UTF-8", {"patient", "add", "--id", "P-1", "--name", "Jeanne Martin", "--height", "1.64", "--mass",
                             "58.5", "--birth-date", "1950-03-12", "--range-elbow", "20,105.5"});
  ASSERT_EQ(added.exit_code, 0) << added.err;
  EXPECT_EQ(added.out, "patient P-1 ajouté\n");

  const auto fr = ulelIn("fr_FR.UTF-8", {"patient", "show", "--id", "P-1"});
  ASSERT_EQ(fr.exit_code, 0) << fr.err;
  EXPECT_TRUE(has(fr.out, "  naissance     12/03/1950\n")) << fr.out;
  EXPECT_TRUE(has(fr.out, "  taille        1,64 m\n")) << fr.out;
  EXPECT_TRUE(has(fr.out, "  masse         58,5 kg\n")) << fr.out;
  EXPECT_TRUE(has(fr.out, "amplitude coude    de 20,0° à 105,5°")) << fr.out;

  const auto c = ulelIn("C.UTF-8", {"patient", "show", "--id", "P-1"});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_TRUE(has(c.out, "  born          1950-03-12\n")) << c.out;
  EXPECT_TRUE(has(c.out, "  height        1.64 m\n")) << c.out;
  EXPECT_TRUE(has(c.out, "  elbow    range 20.0° to 105.5°\n")) << c.out;

  // Machine output is the same in every language.
  const auto json_fr = ulelIn("fr_FR.UTF-8", {"patient", "show", "--id", "P-1", "--json"});
  const auto json_c = ulelIn("C.UTF-8", {"patient", "show", "--id", "P-1", "--json"});
  ASSERT_EQ(json_fr.exit_code, 0) << json_fr.err;
  EXPECT_EQ(json_fr.out, json_c.out);
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(json_fr.out)["height_m"].get<double>(), 1.64);
  EXPECT_EQ(nlohmann::json::parse(json_fr.out)["birth_date"], "1950-03-12");

  const auto list = ulelIn("fr_FR.UTF-8", {"patient", "list"});
  ASSERT_EQ(list.exit_code, 0) << list.err;
  EXPECT_TRUE(has(list.out, "dernière séance : jamais, 0 séance(s) terminée(s)")) << list.out;
}

}  // namespace
