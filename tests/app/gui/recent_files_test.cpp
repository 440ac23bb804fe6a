#include "app/gui/recent_files.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace gui {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("rlpr_recent_" + name);
  fs::remove_all(d);
  return d;
}

TEST(RecentFiles, NewestFirstUniqueAndPersistent) {
  fs::path dir = freshDir("persist");
  std::string error;
  {
    RecentFiles r(dir.string(), RecentConfig{3});
    ASSERT_TRUE(r.load(error)) << error;  // no file yet: empty
    EXPECT_TRUE(r.paths().empty());
    for (const char* p : {"/a.json", "/b.json", "/c.json", "/a.json", "/d.json"})
      ASSERT_TRUE(r.add(p, error)) << error;
    EXPECT_EQ(r.paths(), (std::vector<std::string>{"/d.json", "/a.json", "/c.json"}));
  }
  RecentFiles again(dir.string(), RecentConfig{3});
  ASSERT_TRUE(again.load(error)) << error;
  EXPECT_EQ(again.paths(), (std::vector<std::string>{"/d.json", "/a.json", "/c.json"}));
  ASSERT_TRUE(again.remove("/a.json", error));
  EXPECT_EQ(again.paths().size(), 2u);
  EXPECT_EQ(again.file(), (dir / "recent.json").string());
}

TEST(RecentFiles, BrokenFileIsAnErrorNamingIt) {
  fs::path dir = freshDir("broken");
  fs::create_directories(dir);
  std::ofstream(dir / "recent.json") << "{\"recent\": 3}";
  RecentFiles r(dir.string());
  std::string error;
  EXPECT_FALSE(r.load(error));
  EXPECT_EQ(error, (dir / "recent.json").string() + ": expected {\"recent\": [paths]}");
  EXPECT_TRUE(r.paths().empty());
}

TEST(RecentFiles, ConfigDirFollowsXdg) {
  const char* old = std::getenv("XDG_CONFIG_HOME");
  std::string saved = old ? old : "";
  setenv("XDG_CONFIG_HOME", "/tmp/xdg-test", 1);
  EXPECT_EQ(defaultConfigDir(), "/tmp/xdg-test/rlpr-lab");
  unsetenv("XDG_CONFIG_HOME");
  const char* home = std::getenv("HOME");
  if (home) {
    EXPECT_EQ(defaultConfigDir(), std::string(home) + "/.config/rlpr-lab");
  }
  if (old) setenv("XDG_CONFIG_HOME", saved.c_str(), 1);
}

}  // namespace
}  // namespace gui
