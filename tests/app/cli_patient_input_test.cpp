// Patient identifiers as typed: look-alikes name the same patient or are refused; names
// with control characters cannot act on the terminal.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"

namespace ulel::test {
namespace {
using ::testing::HasSubstr;
using ::testing::Not;

using CliPatientInput = CliFixture;

TEST_F(CliPatientInput, LookAlikeIdentifiersAreOneAndTheSamePatientOrRefused) {
  addPatient("P1");
  struct Case {
    const char* id;
    const char* why;
  };
  for (const Case& c : {Case{"p1", "already exists"}, Case{" P1", "already exists"}, Case{"P1 ", "already exists"},
                        Case{"P1\u200b", "U+200B"}, Case{"   ", "is empty"}, Case{"P\u00ad1", "U+00AD"}}) {
    const auto r = ulel({"patient", "add", "--id", c.id, "--name", "Look Alike"});
    EXPECT_EQ(r.exit_code, 2) << "'" << c.id << "': " << r.out << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.why)) << c.id;
  }
  const auto list = ulel({"patient", "list", "--json"});
  ASSERT_EQ(list.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(list.out).size(), 1u) << list.out;  // still one patient
  const auto show = ulel({"patient", "show", "--id", " p1 "});
  EXPECT_EQ(show.exit_code, 0) << show.err;
  EXPECT_THAT(show.out, HasSubstr("P1  Test Patient"));
}

TEST_F(CliPatientInput, NfcAndCaseFoldingMakeComposedAndDecomposedAccentsOneIdentifier) {
  addPatient("\u00c9LODIE-7");                                                                // É precomposed
  const auto r = ulel({"patient", "add", "--id", "e\u0301lodie-7", "--name", "Decomposed"});  // e + combining acute
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("already exists"));
}

TEST_F(CliPatientInput, TheLengthLimitCountsCharacters) {
  std::string sixty_four, sixty_five;
  for (int i = 0; i < 64; ++i) sixty_four += "\u00e9";  // 128 bytes
  sixty_five = sixty_four + "\u00e9";
  EXPECT_EQ(ulel({"patient", "add", "--id", sixty_four, "--name", "Long"}).exit_code, 0);
  const auto r = ulel({"patient", "add", "--id", sixty_five, "--name", "Longer"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("has 65 characters, more than the limit of 64"));
}

TEST_F(CliPatientInput, ABirthDateInTheFutureOrBefore1900IsRefused) {
  for (const char* date : {"2999-01-01", "1899-12-31"}) {
    const auto r = ulel({"patient", "add", "--id", "B-1", "--name", "Born", "--birth-date", date});
    EXPECT_EQ(r.exit_code, 2) << date;
    EXPECT_THAT(r.err, HasSubstr("patient birth date")) << date;
  }
  EXPECT_EQ(ulel({"patient", "add", "--id", "B-1", "--name", "Born", "--birth-date", "1930-06-01"}).exit_code, 0);
}

TEST_F(CliPatientInput, ControlCharactersInNamesAreEscapedOnOutput) {
  importExample("elbow-gentle-cpm.json");
  const std::string evil = "Eve\x1b[2J\x1b]0;owned\x07 Smith\u202e";
  ASSERT_EQ(ulel({"patient", "add", "--id", "E-1", "--name", evil, "--notes", "line1\nline2"}).exit_code, 0);
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"patient", "list"}, {"patient", "show", "--id", "E-1"}, {"report", "--patient", "E-1"}}) {
    const auto r = ulel(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_THAT(r.out, Not(HasSubstr("\x1b"))) << args[0];
    EXPECT_THAT(r.out, Not(HasSubstr("\x07"))) << args[0];
    EXPECT_THAT(r.out, Not(HasSubstr("\u202e"))) << args[0];
    EXPECT_THAT(r.out, HasSubstr("Eve\\x1b[2J\\x1b]0;owned\\x07 Smith\\u202e")) << args[0] << ": " << r.out;
  }
  EXPECT_THAT(ulel({"patient", "show", "--id", "E-1"}).out, HasSubstr("line1\\nline2"));
  // JSON keeps the exact text (escaped by the JSON writer).
  EXPECT_THAT(ulel({"patient", "show", "--id", "E-1", "--json"}).out, HasSubstr("Eve\\u001b[2J"));
}

}  // namespace
}  // namespace ulel::test
