// File menus driven through the UI, headless: export a 3D model and import it back by a slice
// (undoable), SVG and ROS exports, recent files, the background image and its calibration.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/gui/input_state.h"
#include "engine/io/atomic_file.h"
#include "engine/map/building_import.h"
#include "engine/map/mesh_io.h"
#include "engine/map/ros_map.h"
#include "engine/render/image.h"
#include "gui_driver.h"
#include "tests/engine/map/slam_grid.h"

namespace gui::test {
namespace {

namespace fs = std::filesystem;

const char* kRoom = R"({
  "format": "rlpr-map", "version": 1, "name": "room",
  "walls": [
    {"a": [0, 0], "b": [8, 0]}, {"a": [8, 0], "b": [8, 6], "color": 2},
    {"a": [8, 6], "b": [0, 6]}, {"a": [0, 6], "b": [0, 0], "color": 4}
  ],
  "goals": [{"disc": {"center": [6.5, 4.5], "radius": 0.7}}]
})";

class FilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = tempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    path_ = writeFile(dir_, "room.json", kRoom);
    EditorConfig c = testConfig(dir_);
    c.mapPath = path_;
    gui_ = std::make_unique<GuiDriver>(c);
    ASSERT_EQ(gui_->error(), "");
  }
  // Opens File > `sub` > `item` through the menus.
  void menu(const std::string& sub, const std::string& item) {
    GuiDriver& g = *gui_;
    ASSERT_TRUE(g.clickItem("menu:File"));
    g.frames(1);
    if (!sub.empty()) {
      Vec2 a, b;
      ASSERT_TRUE(g.app().itemRect("menu:" + sub, a, b));
      g.moveTo(0.5 * (a + b));
      g.frames(2);
    }
    ASSERT_TRUE(g.clickItem("menu:" + item)) << item;
    g.frames(2);
    ASSERT_TRUE(g.app().fileBrowser().isOpen());
  }
  std::string dir_, path_;
  std::unique_ptr<GuiDriver> gui_;
};

TEST_F(FilesTest, ExportGlbThenImportTheSliceAsOneUndoableEdit) {
  GuiDriver& g = *gui_;
  menu("Export", "Export glb");
  const std::string glb = dir_ + "/room.glb";
  g.app().fileBrowser().choose(glb);
  g.frames(2);
  ASSERT_TRUE(fs::exists(glb)) << g.app().notice();
  EXPECT_GT(fs::file_size(glb), 1000u);

  g.key(keys::kN, true);
  ASSERT_TRUE(g.app().document().map().walls.empty());
  menu("Import", "Import mesh");
  g.app().fileBrowser().choose(glb);
  g.frames(2);
  const engine::Map& m = g.app().document().map();
  // Four boxes sliced: their outlines, 4 walls each, coloured walls keep their colour.
  EXPECT_EQ(m.walls.size(), 16u) << g.app().notice();
  int blue = 0;
  for (const auto& w : m.walls) blue += w.color == 4;
  EXPECT_EQ(blue, 4);
  g.key(keys::kZ, true);
  EXPECT_TRUE(g.app().document().map().walls.empty());
}

// A robot's occupancy grid (laser rays, holes, clutter, an open border) imported through the
// menu is cleaned as `map import --format ros` cleans it, and is one undoable edit; the other
// menu item imports the same file by the centre lines of its occupied cells.
TEST_F(FilesTest, RosImportOfARobotMapIsCleanedAndUndoable) {
  GuiDriver& g = *gui_;
  const engine::test::SlamGrid s = engine::test::makeSlamGrid({});
  const std::string yaml = dir_ + "/slam.yaml";
  std::string error;
  ASSERT_TRUE(engine::test::writeSlamGrid(s.grid, yaml, error)) << error;
  engine::BuildingImportReport report;
  const std::optional<engine::Map> direct =
      engine::cleanOccupancyToMap(s.grid, "slam", {}, report, error);
  ASSERT_TRUE(direct) << error;
  ASSERT_GT(report.gapsClosed + report.spikesDropped, 0);

  g.key(keys::kN, true);
  menu("Import", "Import ROS");
  g.app().fileBrowser().choose(yaml);
  g.frames(2);
  EXPECT_EQ(g.app().document().map().walls.size(), direct->walls.size()) << g.app().notice();
  EXPECT_NE(g.app().notice().find(std::to_string(report.gapsClosed) + " gaps closed"),
            std::string::npos)
      << g.app().notice();
  g.key(keys::kZ, true);
  EXPECT_TRUE(g.app().document().map().walls.empty());

  menu("Import", "Import ROS centre");
  g.app().fileBrowser().choose(yaml);
  g.frames(2);
  const std::optional<engine::Map> centre = engine::importRosMap(yaml, error);
  ASSERT_TRUE(centre) << error;
  EXPECT_EQ(g.app().document().map().walls.size(), centre->walls.size()) << g.app().notice();
  EXPECT_NE(centre->walls.size(), direct->walls.size());
}

// The editor dies with unsaved edits (no quit): the next editor on the same map offers their
// autosave; Recover brings them back as one undoable, unsaved edit. Discard removes it.
TEST_F(FilesTest, AutosaveOfAnEditorThatDiedIsOfferedAndRecovered) {
  EditorConfig c = testConfig(dir_);
  c.mapPath = path_;
  c.autosave.seconds = 0.05;
  std::string autosaveFile;
  {
    GuiDriver crashed(c);
    ASSERT_EQ(crashed.error(), "");
    crashed.app().document().edit("wall", [](engine::Map& m) {
      m.walls.push_back({{2, 2}, {3, 2}, 0});
      return true;
    });
    crashed.frames(6);
    autosaveFile = crashed.app().files().autosave().fileFor(path_);
    ASSERT_TRUE(fs::exists(autosaveFile));
  }  // destroyed without saving or quitting, as a crash leaves it
  for (const char* answer : {"recover:Recover", "recover:Discard"}) {
    GuiDriver again(c);
    ASSERT_EQ(again.error(), "");
    EXPECT_EQ(again.app().document().map().walls.size(), 4u);  // the file as saved
    ASSERT_TRUE(again.clickItem(answer)) << answer;
    again.frames(2);
    if (std::string(answer) == "recover:Recover") {
      EXPECT_EQ(again.app().document().map().walls.size(), 5u) << again.app().notice();
      EXPECT_TRUE(again.app().document().dirty());
      EXPECT_TRUE(fs::exists(autosaveFile));  // kept until saved or discarded
      again.key(keys::kZ, true);
      EXPECT_EQ(again.app().document().map().walls.size(), 4u);
      again.key(keys::kY, true);
      again.frames(3);  // unsaved again: autosaved again
    } else {
      EXPECT_EQ(again.app().document().map().walls.size(), 4u);
      EXPECT_FALSE(fs::exists(autosaveFile));
    }
  }
}

// A map of the installed data folder is never overwritten: Save asks for another file, and a
// file chosen inside that folder is refused; elsewhere it is saved and becomes the document.
TEST_F(FilesTest, ShippedMapsAreSavedAsACopyElsewhere) {
  EditorConfig c = testConfig(dir_);
  c.mapPath = path_;
  c.readOnlyDir = dir_;
  GuiDriver g(c);
  ASSERT_EQ(g.error(), "");
  auto text = [](const std::string& path) {
    std::string error;
    return engine::readFile(path, error).value_or("missing: " + error);
  };
  const std::string before = text(path_);
  g.app().document().edit("wall", [](engine::Map& m) {
    m.walls.push_back({{2, 2}, {3, 2}, 0});
    return true;
  });
  g.key(keys::kS, true);
  g.frames(2);
  ASSERT_TRUE(g.app().fileBrowser().isOpen());
  EXPECT_NE(g.app().notice().find("shipped map"), std::string::npos) << g.app().notice();
  g.app().fileBrowser().choose(path_);
  g.frames(2);
  EXPECT_EQ(text(path_), before);
  EXPECT_NE(g.app().notice().find("not saved"), std::string::npos) << g.app().notice();
  EXPECT_TRUE(g.app().document().dirty());

  const std::string copy = dir_ + "-copy.json";
  g.key(keys::kS, true);
  g.frames(2);
  g.app().fileBrowser().choose(copy);
  g.frames(2);
  EXPECT_EQ(text(path_), before);
  ASSERT_TRUE(fs::exists(copy)) << g.app().notice();
  EXPECT_EQ(g.app().document().path(), copy);
  EXPECT_FALSE(g.app().document().dirty());
  fs::remove(copy);
}

TEST_F(FilesTest, SvgObjAndRosExports) {
  GuiDriver& g = *gui_;
  menu("Export", "Export svg");
  g.app().fileBrowser().choose(dir_ + "/room");  // the extension is added
  g.frames(2);
  std::ifstream svg(dir_ + "/room.svg");
  std::stringstream ss;
  ss << svg.rdbuf();
  EXPECT_NE(ss.str().find("<svg"), std::string::npos) << g.app().notice();

  menu("Export", "Export obj");
  g.app().fileBrowser().choose(dir_ + "/room.obj");
  g.frames(2);
  EXPECT_TRUE(fs::exists(dir_ + "/room.obj")) << g.app().notice();
  EXPECT_TRUE(fs::exists(dir_ + "/room.mtl"));

  menu("Export", "Export ros");
  g.app().fileBrowser().choose(dir_ + "/room.yaml");
  g.frames(2);
  EXPECT_TRUE(fs::exists(dir_ + "/room.yaml")) << g.app().notice();
  EXPECT_TRUE(fs::exists(dir_ + "/room.pgm"));
}

TEST_F(FilesTest, OpenedMapsGoToTheRecentFiles) {
  std::ifstream in(dir_ + "/config/recent.json");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find(fs::path(path_).lexically_normal().string()), std::string::npos) << ss.str();
}

TEST_F(FilesTest, BackgroundImageIsCalibratedFromALineOfKnownLength) {
  GuiDriver& g = *gui_;
  // A 200 x 100 px scan: white with a black line.
  std::vector<uint8_t> px(200 * 100 * 4, 255);
  for (int x = 20; x < 180; ++x) px[static_cast<size_t>((50 * 200 + x) * 4)] = 0;
  std::string png = dir_ + "/scan.png", error;
  ASSERT_TRUE(engine::writePng(png, 200, 100, px, error)) << error;
  menu("", "Background");
  g.app().fileBrowser().choose(png);
  g.frames(2);
  ASSERT_TRUE(g.app().background().loaded()) << g.app().notice();
  EXPECT_EQ(g.app().background().width, 200);
  EXPECT_DOUBLE_EQ(g.app().background().metresPerPixel, 0.05);  // 10 m x 5 m
  // Two clicks 4 m apart on the image are really 8 m apart: twice the scale.
  g.key(keys::kK);
  g.setAlt(true);
  g.clickWorld(Vec2(1.0, 2.5));
  g.clickWorld(Vec2(5.0, 2.5));
  g.setAlt(false);
  g.type("8");
  g.key(keys::kEnter);
  // Clicks land on whole pixels (ImGui rounds the mouse): tolerances of a pixel or two.
  const double onePx = 1.0 / g.app().camera().zoom();
  EXPECT_NEAR(g.app().background().metresPerPixel, 0.1, 0.1 * 2.0 * onePx / 4.0);
  EXPECT_NEAR(g.app().background().origin.x(), -1.0, 4.0 * onePx);  // the first point stays put
  // The map is drawn over the image: the viewport is not blank white there.
  g.frames(1);
  std::vector<uint8_t> fb;
  g.host().readPixels(fb);
  Vec2 at = g.app().worldToWindow(Vec2(4.0, 2.45));  // on the scan's black line
  size_t i = (static_cast<size_t>(at.y()) * kWidth + static_cast<size_t>(at.x())) * 4;
  EXPECT_LT(fb[i], 200) << "the background line should show through";
}

}  // namespace
}  // namespace gui::test
