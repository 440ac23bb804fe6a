// "auto landmarks" in the editor (Paint tool): colours the open map by the scheme of the shipped
// offices (engine/map/auto_landmarks.h) as one undoable edit.
#pragma once

#include <cstdint>
#include <string>

#include "app/gui/document.h"

namespace gui {

/// Colours the walls of the document's map as one undo step "auto landmarks" (seed `seed`).
/// False with `message` saying why ("needs a valid map: ...") if the map does not validate, the
/// document unchanged; on success `message` summarises what was coloured.
bool applyAutoLandmarks(Document& doc, uint64_t seed, std::string& message);

}  // namespace gui
