#include "app/gui/autosave.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "app/gui/document.h"
#include "engine/io/atomic_file.h"
#include "engine/map/map_io.h"

namespace gui {
namespace {

namespace fs = std::filesystem;

fs::path freshDir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("rlpr_autosave_" + name + "_" +
                                            std::to_string(static_cast<long>(getpid())));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

engine::Map room() {
  engine::Map m;
  m.name = "room";
  m.walls = {{{0, 0}, {4, 0}}, {{4, 0}, {4, 3}}, {{4, 3}, {0, 3}}, {{0, 3}, {0, 0}}};
  return m;
}

void addWall(Document& doc, double x) {
  doc.edit("wall", [x](engine::Map& m) {
    m.walls.push_back({{x, 1}, {x, 2}});
    return true;
  });
}

// Writes after `seconds`, once per change, what the document shows; gone once it is saved.
TEST(Autosave, WritesUnsavedEditsAfterTheIntervalAndRemovesThemOnSave) {
  const fs::path dir = freshDir("cycle");
  std::string error;
  const std::string path = (dir / "room.json").string();
  ASSERT_TRUE(engine::saveMap(room(), path, error)) << error;
  Document doc;
  doc.reset(room(), path);
  Autosave a((dir / "config").string(), AutosaveConfig{10.0});
  const std::string file = a.fileFor(path);
  EXPECT_EQ(fs::path(file).parent_path(), dir / "config" / "autosave");
  EXPECT_EQ(fs::path(file).filename().string().rfind("room-", 0), 0u) << file;
  EXPECT_NE(a.fileFor(path), a.fileFor((dir / "other" / "room.json").string()));

  ASSERT_TRUE(a.tick(doc, 0.0, error)) << error;
  EXPECT_FALSE(fs::exists(file));  // nothing unsaved
  addWall(doc, 1.0);
  ASSERT_TRUE(a.tick(doc, 1.0, error)) << error;
  ASSERT_TRUE(fs::exists(file));
  EXPECT_EQ(engine::loadMap(file, error, {.requireGoal = false})->walls.size(), 5u);
  addWall(doc, 2.0);
  ASSERT_TRUE(a.tick(doc, 5.0, error)) << error;  // within the interval: not yet
  EXPECT_EQ(engine::loadMap(file, error, {.requireGoal = false})->walls.size(), 5u);
  ASSERT_TRUE(a.tick(doc, 11.5, error)) << error;
  EXPECT_EQ(engine::loadMap(file, error, {.requireGoal = false})->walls.size(), 6u);

  ASSERT_TRUE(doc.save(path, error)) << error;
  ASSERT_TRUE(a.tick(doc, 12.0, error)) << error;
  EXPECT_FALSE(fs::exists(file));
}

// find offers only an autosave that differs from the map as opened; discard removes it.
TEST(Autosave, FindsOnlyWhatDiffersAndDiscards) {
  const fs::path dir = freshDir("find");
  std::string error;
  Document doc;  // untitled
  Autosave a((dir / "config").string(), AutosaveConfig{1.0});
  addWall(doc, 1.0);
  ASSERT_TRUE(a.tick(doc, 0.0, error)) << error;
  const std::string file = a.fileFor("");
  EXPECT_EQ(fs::path(file).filename(), "untitled.json");
  ASSERT_TRUE(fs::exists(file));

  std::optional<AutosaveFound> found = a.find("", room(), error);
  ASSERT_TRUE(found) << error;
  EXPECT_EQ(found->map.walls.size(), 1u);
  EXPECT_EQ(found->file, file);
  EXPECT_EQ(found->when.size(), 16u) << found->when;  // YYYY-MM-DD HH:MM
  EXPECT_FALSE(a.find("", doc.map(), error));          // the same map: nothing to recover
  EXPECT_FALSE(a.find((dir / "none.json").string(), room(), error));
  EXPECT_EQ(error, "");

  a.discard("");
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(a.find("", room(), error));
}

// A broken autosave is reported (naming its file), never taken, never removed.
TEST(Autosave, BrokenAutosaveIsAnErrorNamingItsFile) {
  const fs::path dir = freshDir("broken");
  Autosave a((dir / "config").string());
  const std::string file = a.fileFor("");
  fs::create_directories(fs::path(file).parent_path());
  std::string error;
  ASSERT_TRUE(engine::writeFileAtomic(file, "{\"format\": \"rlpr-map\", \"walls\": 3", error));
  EXPECT_FALSE(a.find("", room(), error));
  EXPECT_NE(error.find(file), std::string::npos) << error;
  EXPECT_TRUE(fs::exists(file));
}

// No folder: autosave is off and writes nothing.
TEST(Autosave, NoFolderWritesNothing) {
  Autosave a("");
  Document doc;
  addWall(doc, 1.0);
  std::string error;
  EXPECT_TRUE(a.tick(doc, 100.0, error));
  EXPECT_EQ(a.fileFor(""), "");
}

}  // namespace
}  // namespace gui
