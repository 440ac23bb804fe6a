#include "app/gui/tool_common.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace gui {

std::string formatLength(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f m", metres);
  return buf;
}

std::string formatDegrees(double degrees) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f°", degrees);
  return buf;
}

void drawSelection(const engine::Map& map, const Selection& sel, const engine::Camera& camera,
                   engine::DrawList& list) {
  const double px = 1.0 / camera.zoom();
  for (int i : sel.walls) {
    if (i < 0 || i >= static_cast<int>(map.walls.size())) continue;
    const engine::Wall& w = map.walls[static_cast<size_t>(i)];
    list.line(w.a, w.b, kSelected.withAlpha(0.55f), 9.0f, engine::LineCap::kRound);
    list.disc(w.a, 4.0 * px, kSelected);
    list.disc(w.b, 4.0 * px, kSelected);
  }
  for (int i : sel.landmarks) {
    if (i < 0 || i >= static_cast<int>(map.landmarks.size())) continue;
    list.circle(map.landmarks[static_cast<size_t>(i)].pos, 9.0 * px, kSelected, 2.5f);
  }
  auto region = [&](const engine::Region& r) {
    if (r.kind == engine::Region::Kind::kDisc)
      list.circle(r.center, r.radius, kSelected, 3.0f);
    else
      list.polyline(r.polygon, kSelected, 3.0f, true);
  };
  for (int i : sel.starts)
    if (i >= 0 && i < static_cast<int>(map.starts.size())) region(map.starts[static_cast<size_t>(i)]);
  for (int i : sel.goals)
    if (i >= 0 && i < static_cast<int>(map.goals.size())) region(map.goals[static_cast<size_t>(i)]);
}

void drawSnapMark(const Snapped& s, const engine::Camera& camera, engine::DrawList& list) {
  if (s.kind == SnapKind::kNone) return;
  double r = (s.kind == SnapKind::kEndpoint ? 7.0 : 4.0) / camera.zoom();
  list.circle(s.point, r, kSnapMark, 2.0f);
}

void drawTag(const Vec2& world, const std::string& text, const engine::Camera& camera,
             engine::DrawList& list) {
  Vec2 p = camera.worldToScreen(world) + Vec2(14.0, 14.0);
  list.setSpace(engine::Space::kScreen);
  Vec2 size = engine::DrawList::measureText(text, 14.0f);
  list.rect(p - Vec2(3.0, 2.0), p + size + Vec2(3.0, 2.0), engine::Color::hex(0xFFFFFF, 0.85f));
  list.text(p, text, engine::Color::hex(0x1A1A1A), 14.0f);
  list.setSpace(engine::Space::kWorld);
}

bool parseLengthAngle(const std::string& text, double& length, double& angleDeg, bool& hasAngle) {
  std::string t = text;
  for (char& c : t)
    if (c == ',' || c == ';' || c == '<' || c == '@') c = ' ';
  const char* p = t.c_str();
  char* end = nullptr;
  length = std::strtod(p, &end);
  if (end == p || !std::isfinite(length) || length <= 0.0) return false;
  p = end;
  while (*p == ' ') ++p;
  hasAngle = false;
  if (*p == '\0') return true;
  angleDeg = std::strtod(p, &end);
  if (end == p || !std::isfinite(angleDeg)) return false;
  p = end;
  while (*p == ' ') ++p;
  if (*p != '\0') return false;
  hasAngle = true;
  return true;
}

bool editNumberBuffer(const ViewportInput& in, std::string& buffer) {
  bool changed = false;
  for (unsigned c : in.chars) {
    bool ok = (c >= '0' && c <= '9') || c == '.' || c == '-' ||
              (!buffer.empty() && (c == ',' || c == ' ' || c == ';' || c == '<' || c == '@'));
    if (ok) {
      buffer.push_back(static_cast<char>(c));
      changed = true;
    }
  }
  if (in.backspace && !buffer.empty()) {
    buffer.pop_back();
    changed = true;
  }
  return changed;
}

}  // namespace gui
