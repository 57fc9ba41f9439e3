// The classification table of the verification cases (src/verify/classification.cpp): every case
// folder under verification/ has exactly one class from the five names, and the table lists no case
// that does not exist. (The registered cases themselves are checked through `cohbench verify
// --list --json` in tests/cli/foundation_cli.sh, since the unit binary does not link them.)
#include "verify/classification.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>

using namespace cohbench::verify;

namespace {
std::set<std::string> case_folders() {
  std::set<std::string> ids;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(COHBENCH_SOURCE_DIR) / "verification")) {
    const std::string name = e.path().filename().string();
    if (!e.is_directory() || name.rfind("V-", 0) != 0) continue;
    ids.insert(name.substr(0, name.find('_')));
  }
  return ids;
}
}  // namespace

TEST(VerifyClassification, EveryCaseFolderHasOneOfTheFiveClasses) {
  const auto ids = case_folders();
  ASSERT_GE(ids.size(), 30u);
  const auto& names = case_class_names();
  ASSERT_EQ(names.size(), 5u);
  for (const auto& id : ids) {
    const std::string c = case_class(id);
    EXPECT_FALSE(c.empty()) << id << " has no class in src/verify/classification.cpp";
    EXPECT_NE(std::find(names.begin(), names.end(), c), names.end()) << id << ": unknown class '" << c << "'";
  }
}

TEST(VerifyClassification, TableListsOnlyExistingCases) {
  const auto ids = case_folders();
  for (const auto& [id, c] : case_class_table()) EXPECT_TRUE(ids.count(id)) << id << " (" << c << ") has no folder";
  EXPECT_TRUE(case_class("V-NOPE-001").empty());
  EXPECT_EQ(case_class("V-CON-001"), "analytic");
}
