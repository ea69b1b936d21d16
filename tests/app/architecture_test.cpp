// The app layer's include rules (README, Layout; app/CMakeLists.txt's targets): the services
// include neither the command line nor the GUI, the GUI and the command line not each other, and the
// front ends reach storage only through the services. Reads every .cpp/.hpp under app/ (main.cpp, the
// executable, may include all of them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

/// Files under any of `from` (folders of app/) may not include a header whose quoted path starts with `prefix`.
struct IncludeRule {
  std::vector<std::string> from;
  std::string prefix;
};

struct Violation {
  std::string file;  ///< relative to the app folder, '/'-separated
  int line = 0;
  std::string include;

  bool operator==(const Violation&) const = default;
};

std::ostream& operator<<(std::ostream& os, const Violation& v) {
  return os << v.file << ":" << v.line << ": #include \"" << v.include << "\"";
}

// The services library (ulel_services): every folder it globs, present or to come.
const std::vector<std::string> kServiceDirs{"access",    "accounts", "audit",   "devices", "patients",
                                            "protocols", "report",   "session", "storage", "text"};

std::vector<std::string> with(std::vector<std::string> dirs, const std::vector<std::string>& more) {
  dirs.insert(dirs.end(), more.begin(), more.end());
  return dirs;
}

/// The services and the charts (plots/) include no cli/ and no gui/; the CLI no gui/ (the executable, main.cpp,
/// hands the CLI the station: cli/gui_entry.hpp).
const std::vector<IncludeRule> kServiceRules{
    {with(kServiceDirs, {"plots"}), "cli/"},
    {with(kServiceDirs, {"plots", "cli"}), "gui/"},
};
/// The GUI includes no cli/ (ulel_gui does not link ulel_cli).
const std::vector<IncludeRule> kGuiRules{{{"gui"}, "cli/"}};
const std::vector<IncludeRule> kLayerRules = [] {
  std::vector<IncludeRule> all = kServiceRules;
  all.insert(all.end(), kGuiRules.begin(), kGuiRules.end());
  return all;
}();
/// The front ends call the storage services, never the repositories (issue 17, item 3).
const std::vector<IncludeRule> kStorageRules{{{"gui", "cli"}, "ulel/database/"}};

/// The quoted includes of one file: (line number, path).
std::vector<std::pair<int, std::string>> quotedIncludes(const fs::path& file) {
  static const std::regex include_line(R"re(^\s*#\s*include\s*"([^"]+)")re");
  std::vector<std::pair<int, std::string>> found;
  std::ifstream in(file);
  std::string text;
  for (int n = 1; std::getline(in, text); ++n) {
    std::smatch m;
    if (std::regex_search(text, m, include_line)) found.emplace_back(n, m[1].str());
  }
  return found;
}

/// Every .cpp/.hpp under app_dir, relative and '/'-separated, sorted.
std::vector<std::string> sourceFiles(const fs::path& app_dir) {
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(app_dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string ext = entry.path().extension().string();
    if (ext == ".cpp" || ext == ".hpp") files.push_back(fs::relative(entry.path(), app_dir).generic_string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// The includes under app_dir that break a rule.
std::vector<Violation> findViolations(const fs::path& app_dir, const std::vector<IncludeRule>& rules) {
  std::vector<Violation> violations;
  for (const std::string& file : sourceFiles(app_dir)) {
    const std::string top = file.substr(0, file.find('/'));
    for (const auto& [line, include] : quotedIncludes(app_dir / file)) {
      for (const IncludeRule& rule : rules) {
        const bool applies = std::find(rule.from.begin(), rule.from.end(), top) != rule.from.end();
        if (applies && include.starts_with(rule.prefix)) {
          violations.push_back({file, line, include});
          break;
        }
      }
    }
  }
  return violations;
}

std::string listed(const std::vector<Violation>& violations) {
  std::ostringstream os;
  for (const Violation& v : violations) os << "\n  " << v;
  return os.str();
}

const fs::path kAppDir = fs::path(ULEL_SOURCE_DIR) / "app";

TEST(Architecture, TheCheckReadsTheWholeAppFolder) {
  const auto files = sourceFiles(kAppDir);
  EXPECT_GT(files.size(), 150u);  // not vacuously clean: the app has some 200 source files
  EXPECT_NE(std::find(files.begin(), files.end(), "session/session_service.cpp"), files.end());
  EXPECT_NE(std::find(files.begin(), files.end(), "gui/session/session_page.cpp"), files.end());
  EXPECT_FALSE(quotedIncludes(kAppDir / "session/session_service.cpp").empty());
}

TEST(Architecture, TheServicesIncludeNeitherTheCommandLineNorTheGuiAndTheCommandLineNotTheGui) {
  const auto violations = findViolations(kAppDir, kServiceRules);
  EXPECT_TRUE(violations.empty()) << "includes across the layers (README, Layout):" << listed(violations);
}

TEST(Architecture, TheGuiDoesNotIncludeTheCommandLine) {
  const auto violations = findViolations(kAppDir, kGuiRules);
  EXPECT_TRUE(violations.empty()) << "gui/ includes cli/ (README, Layout):" << listed(violations);
}

TEST(Architecture, TheFrontEndsReachStorageOnlyThroughTheServices) {
  const auto violations = findViolations(kAppDir, kStorageRules);
  EXPECT_TRUE(violations.empty()) << "gui/ or cli/ includes the database (use a service):" << listed(violations);
}

/// A scratch app folder with the given files (path -> content), removed at the end.
class PlantedTree {
 public:
  explicit PlantedTree(const std::vector<std::pair<std::string, std::string>>& files)
      : dir_(fs::temp_directory_path() / ("ulel_architecture_" + std::to_string(std::random_device{}()))) {
    for (const auto& [path, content] : files) {
      fs::create_directories((dir_ / path).parent_path());
      std::ofstream(dir_ / path) << content;
    }
  }
  ~PlantedTree() {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  PlantedTree(const PlantedTree&) = delete;
  PlantedTree& operator=(const PlantedTree&) = delete;
  [[nodiscard]] const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
};

TEST(Architecture, TheCheckFindsEachPlantedWrongInclude) {
  const PlantedTree tree({
      {"session/session_service.cpp", "#include \"session/session_service.hpp\"\n\n#include \"cli/cli_support.hpp\"\n"},
      {"report/deep/chart.hpp", "#pragma once\n  #  include \"gui/station.hpp\"\n"},
      {"accounts/account_service.cpp", "#include <QString>\n#include \"cli/login_option.hpp\"\n"},
      {"gui/session/session_page.cpp", "#include \"session/session_service.hpp\"\n#include \"cli/cli_support.hpp\"\n"},
      {"plots/line_chart.cpp", "#include \"gui/page_widgets.hpp\"\n"},
      {"cli/gui_command.cpp", "#include \"cli/cli_support.hpp\"\n#include \"gui/station.hpp\"\n"},
      // Allowed: the front ends include the services and their own folder; a commented-out include is none.
      {"cli/session_command.cpp", "#include \"session/session_request.hpp\"\n// #include \"gui/station.hpp\"\n"},
      {"gui/station.cpp", "#include \"patients/patient_identifier.hpp\"\n#include \"gui/station.hpp\"\n"},
      {"text/notes.txt", "#include \"cli/cli_support.hpp\"\n"},  // not a source file
  });
  const std::vector<Violation> expected{
      {"accounts/account_service.cpp", 2, "cli/login_option.hpp"},
      {"cli/gui_command.cpp", 2, "gui/station.hpp"},
      {"gui/session/session_page.cpp", 2, "cli/cli_support.hpp"},
      {"plots/line_chart.cpp", 1, "gui/page_widgets.hpp"},
      {"report/deep/chart.hpp", 2, "gui/station.hpp"},
      {"session/session_service.cpp", 3, "cli/cli_support.hpp"},
  };
  EXPECT_EQ(findViolations(tree.dir(), kLayerRules), expected) << listed(findViolations(tree.dir(), kLayerRules));
}

TEST(Architecture, TheStorageCheckFindsADatabaseIncludeInAFrontEnd) {
  const PlantedTree tree({
      {"gui/patients/patient_editor.cpp", "#include \"ulel/database/patients.hpp\"\n"},
      {"cli/patient_command.cpp", "#include \"cli/cli_support.hpp\"\n#include \"ulel/database/error.hpp\"\n"},
      {"session/session_recording.cpp", "#include \"ulel/database/device_lock.hpp\"\n"},  // a service: allowed
  });
  const std::vector<Violation> expected{
      {"cli/patient_command.cpp", 2, "ulel/database/error.hpp"},
      {"gui/patients/patient_editor.cpp", 1, "ulel/database/patients.hpp"},
  };
  EXPECT_EQ(findViolations(tree.dir(), kStorageRules), expected);
}

}  // namespace
