#include "app/gui/auto_landmarks_edit.h"

#include <gtest/gtest.h>

#include "engine/map/generator.h"
#include "engine/map/map_io.h"

namespace gui {
namespace {

engine::Map plainFloor() {
  engine::GeneratorConfig g;
  g.seed = 2;
  g.density = 0.0;
  return engine::generateOffice(g).map;
}

int coloured(const engine::Map& m) {
  int n = 0;
  for (const engine::Wall& w : m.walls) n += w.color != 0 ? 1 : 0;
  return n;
}

TEST(AutoLandmarksEdit, OneUndoableStep) {
  Document doc;
  doc.reset(plainFloor(), "");
  const std::string before = engine::mapToJson(doc.map());
  std::string message;
  ASSERT_TRUE(applyAutoLandmarks(doc, 3, message)) << message;
  EXPECT_NE(message.find("rooms"), std::string::npos) << message;
  EXPECT_GT(coloured(doc.map()), 5);
  EXPECT_TRUE(doc.dirty());
  EXPECT_EQ(doc.history().undoLabel(), "auto landmarks");
  const std::string after = engine::mapToJson(doc.map());
  ASSERT_TRUE(doc.undo());
  EXPECT_EQ(engine::mapToJson(doc.map()), before);
  ASSERT_TRUE(doc.redo());
  EXPECT_EQ(engine::mapToJson(doc.map()), after);
}

TEST(AutoLandmarksEdit, InvalidMapIsLeftAlone) {
  engine::Map m = plainFloor();
  m.goals.clear();
  Document doc;
  doc.reset(m, "");
  std::string message;
  EXPECT_FALSE(applyAutoLandmarks(doc, 1, message));
  EXPECT_EQ(message.rfind("auto landmarks needs a valid map: ", 0), 0u) << message;
  EXPECT_FALSE(doc.dirty());
  EXPECT_FALSE(doc.undo());
}

}  // namespace
}  // namespace gui
