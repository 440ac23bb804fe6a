#include "app/gui/input_state.h"
#include "app/gui/tool_common.h"

namespace gui {

std::unique_ptr<Tool> makeTool(ToolKind kind) {
  switch (kind) {
    case ToolKind::kSelect: return makeSelectTool();
    case ToolKind::kWall: return makeWallTool();
    case ToolKind::kDoor: return makeDoorTool();
    case ToolKind::kPaint: return makePaintTool();
    case ToolKind::kLandmark: return makeLandmarkTool();
    case ToolKind::kStart: return makeRegionTool(false);
    case ToolKind::kGoal: return makeRegionTool(true);
    case ToolKind::kInspect: return makeInspectTool();
    case ToolKind::kCalibrate: return makeCalibrateTool();
  }
  return makeSelectTool();
}

int toolKey(ToolKind kind) {
  switch (kind) {
    case ToolKind::kSelect: return keys::kV;
    case ToolKind::kWall: return keys::kW;
    case ToolKind::kDoor: return keys::kD;
    case ToolKind::kPaint: return keys::kP;
    case ToolKind::kLandmark: return keys::kL;
    case ToolKind::kStart: return keys::kS;
    case ToolKind::kGoal: return keys::kG;
    case ToolKind::kInspect: return keys::kI;
    case ToolKind::kCalibrate: return keys::kK;
  }
  return keys::kV;
}

}  // namespace gui
