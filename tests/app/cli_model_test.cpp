// `ulel model` against the core model and the model card's reference point.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "run_ulel.hpp"
#include "ulel/model/device_config.hpp"
#include "ulel/model/dynamics.hpp"

namespace {
using ulel::test::runUlel;

TEST(CliModel, PrintsModelCardReferencePointAsJson) {
  const auto r = runUlel({"model", "--q", "0.3,1.2,0.1", "--dq", "0.1,-0.2,0.3", "--ddq", "0.5,-0.4,1.0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double expected[3] = {19.910788, 4.574162, 0.433386};  // model card, third reference point
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(j["tau"][i].get<double>(), expected[i], 5e-6);
  for (const char* key : {"M", "C", "G", "Ia"}) EXPECT_TRUE(j.contains(key)) << key;
  // M printed row by row, symmetric; G consistent with tau at rest evaluated separately.
  const auto config = ulel::model::defaultDeviceConfig();
  const ulel::Mat3 M = ulel::model::inertiaMatrix(config.geometry, config.chi, ulel::Vec3(0.3, 1.2, 0.1));
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(j["M"][i][k].get<double>(), M(i, k), 1e-12);
  // Ia = J_m N^2 of the default drives (model card: about 3.42, 0.376, 0.0297 kg m^2).
  EXPECT_NEAR(j["Ia"][0].get<double>(), 3.42, 0.01);
  EXPECT_NEAR(j["Ia"][1].get<double>(), 0.376, 0.001);
  EXPECT_NEAR(j["Ia"][2].get<double>(), 0.0297, 0.0002);
}

TEST(CliModel, RefusesMalformedVectorWithClearMessage) {
  const auto r = runUlel({"model", "--q", "0.3,1.2"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--q expects three comma-separated numbers"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(CliModel, RefusesBadConfigFileNamingTheField) {
  char path[] = "/tmp/ulel_cfg_XXXXXX";
  const int fd = mkstemp(path);
  ASSERT_GE(fd, 0);
  const std::string text = R"({"format": "ulel-device-config", "version": 1, "geometry": {"l1_m": "long"}})";
  ASSERT_EQ(write(fd, text.data(), text.size()), static_cast<ssize_t>(text.size()));
  close(fd);
  const auto r = runUlel({"model", "--config", path});
  std::remove(path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("geometry.l1_m"), std::string::npos) << r.err;
}

TEST(CliTopLevel, UnknownCommandFailsAndHelpListsCommands) {
  const auto bad = runUlel({"frobnicate"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("unknown command 'frobnicate'"), std::string::npos);
  const auto help = runUlel({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  for (const char* cmd : {"model", "simulate"}) EXPECT_NE(help.out.find(cmd), std::string::npos) << cmd;
}

}  // namespace

namespace {
TEST(CliTopLevel, HelpFollowsTheLocaleThroughTheEmbeddedTranslations) {
  const char* old = std::getenv("LC_ALL");
  const std::string saved = old ? old : "";
  setenv("LC_ALL", "fr_FR.UTF-8", 1);
  const auto fr = ulel::test::runUlel({"--help"});
  setenv("LC_ALL", "C", 1);
  const auto en = ulel::test::runUlel({"--help"});
  if (old)
    setenv("LC_ALL", saved.c_str(), 1);
  else
    unsetenv("LC_ALL");
  EXPECT_NE(fr.out.find("Commandes :"), std::string::npos) << fr.out;
  EXPECT_NE(en.out.find("Commands:"), std::string::npos) << en.out;
}
}  // namespace
