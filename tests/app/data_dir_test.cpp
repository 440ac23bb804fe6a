// The data folder lookup (RLPR_DATA_DIR, the build tree's pointer file, the installed layout)
// and the resolution of shipped names against it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/lab/data_dir.h"

namespace fs = std::filesystem;

namespace {

class DataDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // The process id keeps two test runs at once (two checkouts) out of each other's folders.
    root_ = fs::temp_directory_path() /
            ("rlpr_data_dir_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
             std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "bin");
  }
  void TearDown() override { fs::remove_all(root_); }
  void write(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
  }
  fs::path root_;
};

TEST_F(DataDirTest, TheEnvironmentWins) {
  write(root_ / "share/rlpr-lab/maps/office.json", "{}");
  fs::create_directories(root_ / "mine");
  lab::DataDir d = lab::findDataDir((root_ / "mine").c_str(), (root_ / "bin").string());
  EXPECT_EQ(d.path, (root_ / "mine").string());
  EXPECT_EQ(d.source, "RLPR_DATA_DIR");
}

TEST_F(DataDirTest, AnEnvironmentThatIsNoFolderIsAnError) {
  write(root_ / "share/rlpr-lab/maps/office.json", "{}");
  lab::DataDir d = lab::findDataDir((root_ / "nowhere").c_str(), (root_ / "bin").string());
  EXPECT_TRUE(d.path.empty());
  EXPECT_NE(d.error.find("RLPR_DATA_DIR="), std::string::npos) << d.error;
}

TEST_F(DataDirTest, ThePointerFileOfABuildTree) {
  fs::create_directories(root_ / "src/maps");
  write(root_ / "bin/rlpr-lab-data", (root_ / "src").string() + "\n");
  lab::DataDir d = lab::findDataDir(nullptr, (root_ / "bin").string());
  EXPECT_EQ(d.path, (root_ / "src").string());
  EXPECT_EQ(d.source, "build tree");
}

TEST_F(DataDirTest, APointerToNothingIsReportedAndTheInstalledFolderUsed) {
  write(root_ / "bin/rlpr-lab-data", (root_ / "gone").string() + "\n");
  lab::DataDir none = lab::findDataDir(nullptr, (root_ / "bin").string());
  EXPECT_TRUE(none.path.empty());
  EXPECT_NE(none.error.find("rlpr-lab-data"), std::string::npos) << none.error;
  fs::create_directories(root_ / "share/rlpr-lab");
  lab::DataDir d = lab::findDataDir(nullptr, (root_ / "bin").string());
  EXPECT_EQ(d.path, (root_ / "share/rlpr-lab").string());
  EXPECT_EQ(d.source, "installed");
}

TEST_F(DataDirTest, NoFolderAtAll) {
  lab::DataDir d = lab::findDataDir(nullptr, (root_ / "bin").string());
  EXPECT_TRUE(d.path.empty());
  EXPECT_EQ(d.source, "none");
}

TEST_F(DataDirTest, LocalFilesWinShippedNamesResolve) {
  write(root_ / "data/maps/office.json", "{}");
  lab::DataDir d;
  d.path = (root_ / "data").string();
  const fs::path cwd = fs::current_path();
  fs::create_directories(root_ / "work");
  fs::current_path(root_ / "work");
  // Not in the working folder: the shipped one.
  EXPECT_EQ(lab::resolveDataPath("maps/office.json", d),
            (root_ / "data/maps/office.json").string());
  // Neither here nor shipped: as given, so the error names what the user typed.
  EXPECT_EQ(lab::resolveDataPath("maps/none.json", d), "maps/none.json");
  // In the working folder: that one.
  write(root_ / "work/maps/office.json", "{}");
  EXPECT_EQ(lab::resolveDataPath("maps/office.json", d), "maps/office.json");
  // Absolute paths are never redirected.
  EXPECT_EQ(lab::resolveDataPath("/nowhere/maps/office.json", d), "/nowhere/maps/office.json");
  fs::current_path(cwd);
}

// Inside means below the folder, component by component, whatever the spelling of the path.
TEST(InsideFolder, ComponentsNotPrefixes) {
  const std::string d = (fs::temp_directory_path() / "rlpr_inside").string();
  EXPECT_TRUE(lab::isInsideFolder(d + "/maps/office.json", d));
  EXPECT_TRUE(lab::isInsideFolder(d + "/maps/../maps/office.json", d + "/"));
  EXPECT_FALSE(lab::isInsideFolder(d + "x/maps/office.json", d));
  EXPECT_FALSE(lab::isInsideFolder(d + "/../office.json", d));
  EXPECT_FALSE(lab::isInsideFolder(d + "/office.json", ""));
  EXPECT_FALSE(lab::isInsideFolder("", d));
}

}  // namespace
