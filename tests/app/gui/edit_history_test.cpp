#include "app/gui/edit_history.h"

#include <gtest/gtest.h>

#include "app/gui/document.h"
#include "engine/map/map_io.h"

namespace gui {
namespace {

using engine::Vec2;

engine::Map withWalls(int n) {
  engine::Map m;
  m.name = "h";
  for (int i = 0; i < n; ++i) m.walls.push_back({Vec2(i, 0), Vec2(i, 1), 0});
  return m;
}

TEST(EditHistory, UndoRedoRestoreExactStates) {
  EditHistory h(withWalls(0));
  uint64_t id0 = h.stateId();
  h.commit(withWalls(1), "one");
  uint64_t id1 = h.stateId();
  h.commit(withWalls(2), "two");
  EXPECT_EQ(h.map().walls.size(), 2u);
  EXPECT_EQ(h.undoLabel(), "two");
  ASSERT_TRUE(h.undo());
  EXPECT_EQ(h.map().walls.size(), 1u);
  EXPECT_EQ(h.stateId(), id1);
  EXPECT_EQ(h.redoLabel(), "two");
  ASSERT_TRUE(h.undo());
  EXPECT_EQ(h.stateId(), id0);
  EXPECT_FALSE(h.undo());
  ASSERT_TRUE(h.redo());
  EXPECT_EQ(h.stateId(), id1);
  // A new edit after undo drops the redo branch.
  h.commit(withWalls(5), "five");
  EXPECT_FALSE(h.canRedo());
  EXPECT_EQ(h.map().walls.size(), 5u);
  EXPECT_NE(h.stateId(), id0);
}

TEST(EditHistory, KeepsAtMostMaxSteps) {
  EditHistory h(withWalls(0), HistoryConfig{3});
  for (int i = 1; i <= 10; ++i) h.commit(withWalls(i), "w");
  EXPECT_EQ(h.undoSteps(), 3u);
  while (h.undo()) {
  }
  EXPECT_EQ(h.map().walls.size(), 7u);
}

TEST(Document, DirtyFollowsSavedState) {
  Document d;
  d.reset(withWalls(1), "");
  EXPECT_FALSE(d.dirty());
  EXPECT_EQ(d.displayName(), "untitled.json");
  d.edit("add", [](engine::Map& m) {
    m.walls.push_back({Vec2(5, 5), Vec2(6, 5), 2});
    return true;
  });
  EXPECT_TRUE(d.dirty());
  ASSERT_TRUE(d.undo());
  EXPECT_FALSE(d.dirty());  // back at the opened state
  ASSERT_TRUE(d.redo());
  EXPECT_TRUE(d.dirty());
  // An edit that reports no change is not recorded.
  size_t steps = d.history().undoSteps();
  d.edit("nothing", [](engine::Map&) { return false; });
  EXPECT_EQ(d.history().undoSteps(), steps);
}

TEST(Document, PreviewBecomesOneUndoStep) {
  Document d;
  d.reset(withWalls(1), "");
  uint64_t rev = d.revision();
  engine::Map m = d.map();
  for (int i = 0; i < 5; ++i) {
    m.walls[0].a.x() += 0.1;
    d.preview(m);
  }
  EXPECT_TRUE(d.previewing());
  EXPECT_GT(d.revision(), rev);
  EXPECT_NEAR(d.map().walls[0].a.x(), 0.5, 1e-12);
  d.commitPreview("move");
  EXPECT_FALSE(d.previewing());
  EXPECT_EQ(d.history().undoSteps(), 1u);
  ASSERT_TRUE(d.undo());
  EXPECT_DOUBLE_EQ(d.map().walls[0].a.x(), 0.0);
}

TEST(Document, SaveWritesAtomicallyAndClearsDirty) {
  std::string path = ::testing::TempDir() + "rlpr_doc_save.json";
  Document d;
  engine::Map m = withWalls(2);
  m.goals.push_back({engine::Region::Kind::kDisc, {}, Vec2(0.5, 0.5), 0.3});
  d.reset(m, "");
  d.edit("add", [](engine::Map& x) {
    x.walls.push_back({Vec2(3, 3), Vec2(4, 3), 1});
    return true;
  });
  std::string error;
  ASSERT_TRUE(d.save(path, error)) << error;
  EXPECT_FALSE(d.dirty());
  EXPECT_EQ(d.path(), path);
  auto back = engine::loadMap(path, error);
  ASSERT_TRUE(back.has_value()) << error;
  EXPECT_EQ(engine::mapToJson(*back), engine::mapToJson(d.map()));
  EXPECT_FALSE(d.save("/nonexistent-dir/x.json", error));
  EXPECT_NE(error.find("/nonexistent-dir/x.json"), std::string::npos) << error;
  EXPECT_FALSE(d.dirty());
}

}  // namespace
}  // namespace gui
