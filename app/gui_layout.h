// Window layouts that follow the display: a layout saved on one display is
// scaled to the one it opens on, and every window is kept on screen.
#pragma once
#include <map>
#include <string>
#include "gui_state.h"

namespace pl::app {

// The default place of a window (by title) on a display of this size with
// this font size: Controls on the left, wide enough for its labels, the
// Render and Scene views (the error plot under the scene view when a
// reference is loaded) above the technique grid and the path inspector.
WindowLayout defaultLayout(const std::string& title, glm::vec2 display, float fontSize, bool withErrorPlot);

// `w` moved (and shrunk if needed) so that it lies inside [0, display].
WindowLayout fitInside(WindowLayout w, glm::vec2 display);

// Every window scaled by display / from (when `from` is known, i.e. > 0)
// and then fitted inside the display.
void fitLayout(std::map<std::string, WindowLayout>& layout, glm::vec2 from, glm::vec2 display);

}  // namespace pl::app
