// The dependency direction of docs/ARCHITECTURE.md, checked on the source text:
//   astro <- estimator, allocator, command_gen, planner3d <- controller <- sim, services;  storage <- services
// storage uses only astro's value types (epochs, vectors, errors); the daemon (services/daemon) never includes the
// simulator; and the numerical core does no I/O: its files include no stream, database, network or logging header.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const std::map<std::string, std::set<std::string>> kAllowed = {
    {"astro", {"astro"}},
    {"estimator", {"astro", "estimator"}},
    {"allocator", {"astro", "allocator"}},
    {"command_gen", {"astro", "allocator", "command_gen"}},
    {"planner3d", {"astro", "planner3d"}},
    {"controller", {"astro", "estimator", "allocator", "command_gen", "planner3d", "controller"}},
    {"sim", {"astro", "estimator", "allocator", "command_gen", "planner3d", "controller", "sim"}},
    {"storage", {"astro", "storage"}},
    {"services", {"astro", "estimator", "allocator", "command_gen", "planner3d", "controller", "sim", "storage",
                  "services"}},
};

// storage may use these parts of astro only (value types, no physics).
const std::vector<std::string> kStorageAstro = {"astro/time/epoch.hpp", "astro/core/errors.hpp",
                                                "astro/core/vector_types.hpp"};

const std::set<std::string> kPureModules = {"astro", "estimator", "allocator", "command_gen", "planner3d"};
const std::vector<std::string> kIoHeaders = {"iostream", "fstream", "sqlite3.h", "boost/asio", "boost/beast",
                                             "spdlog", "filesystem", "cstdlib>"};

struct Violation {
  std::string file, include;
};

std::vector<fs::path> sources_of(const std::string& module) {
  std::vector<fs::path> out;
  const fs::path root = fs::path(DRAGFLEET_SOURCE_DIR) / module;
  if (!fs::exists(root)) return out;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const auto ext = entry.path().extension();
    if (ext == ".hpp" || ext == ".cpp" || ext == ".h") out.push_back(entry.path());
  }
  return out;
}

std::vector<std::string> includes_of(const fs::path& file) {
  static const std::regex kInclude(R"re(^\s*#\s*include\s*[<"]([^>"]+)[>"])re");
  std::vector<std::string> out;
  std::ifstream in(file);
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, kInclude)) out.push_back(m[1]);
  }
  return out;
}

}  // namespace

TEST(Architecture, ModulesIncludeOnlyModulesBelowThem) {
  std::vector<Violation> violations;
  std::size_t files = 0;
  for (const auto& [module, allowed] : kAllowed) {
    for (const auto& file : sources_of(module)) {
      ++files;
      for (const auto& inc : includes_of(file)) {
        const auto slash = inc.find('/');
        if (slash == std::string::npos) continue;
        const std::string target = inc.substr(0, slash);
        if (kAllowed.count(target) && !allowed.count(target)) violations.push_back({file.string(), inc});
      }
    }
  }
  EXPECT_GT(files, 10u);
  for (const auto& v : violations) ADD_FAILURE() << v.file << " includes " << v.include;
}

TEST(Architecture, StorageUsesOnlyAstrosValueTypes) {
  for (const auto& file : sources_of("storage")) {
    for (const auto& inc : includes_of(file)) {
      if (inc.rfind("astro/", 0) != 0) continue;
      if (std::find(kStorageAstro.begin(), kStorageAstro.end(), inc) == kStorageAstro.end()) {
        ADD_FAILURE() << file.string() << " includes " << inc << " (storage holds values, it computes nothing)";
      }
    }
  }
}

// The product is the daemon: the simulator is never one of its dependencies (services/cli's simulate and the
// tests close the loop through it).
TEST(Architecture, TheDaemonDoesNotDependOnTheSimulator) {
  std::size_t files = 0;
  for (const std::string area : {"services/daemon", "services/ingest", "services/client", "services/report"}) {
    for (const auto& file : sources_of(area)) {
      ++files;
      for (const auto& inc : includes_of(file)) {
        if (inc.rfind("sim/", 0) == 0) ADD_FAILURE() << file.string() << " includes " << inc;
      }
    }
  }
  EXPECT_GT(files, 20u);
}

TEST(Architecture, NumericalCoreDoesNoIo) {
  for (const auto& module : kPureModules) {
    for (const auto& file : sources_of(module)) {
      for (const auto& inc : includes_of(file)) {
        for (const auto& io : kIoHeaders) {
          if (inc.find(io) != std::string::npos) ADD_FAILURE() << file.string() << " includes I/O header " << inc;
        }
      }
    }
  }
}
