// Presentation mode: a tour (tour.h) shown in the classroom. Page Down / Page
// Up step forward and back (what presenter remotes send), B blanks the
// screen, A reveals the step's answer, Esc leaves. The step's focused panels
// fill the window above a caption band in large type with a step counter;
// the other panels the step lists stand in a narrow column, everything else
// is hidden. The layout is computed from the display and the font size, so
// it fits any window (1280x720 to a projector's 1920x1080 and beyond).
#pragma once
#include <map>
#include <string>
#include <vector>
#include "gui_state.h"
#include "tour.h"

namespace pl::app {

// The window title of a tour panel name ("grid" -> "Techniques"), or "".
std::string panelWindowTitle(const std::string& panel);

// Where the visible windows go: focused ones side by side across the top
// area, the other visible ones in a column on the right; `bandHeight` at
// the bottom is the caption's.
std::map<std::string, WindowLayout> presentationLayout(const std::vector<std::string>& panels,
                                                       const std::vector<std::string>& focus, glm::vec2 display,
                                                       float bandHeight);

// The tour being shown and where in it the lecture is.
struct TourPlayer {
    Tour tour;
    bool loaded = false;
    size_t step = 0;
    bool presenting = false, blank = false, revealed = false;
    std::vector<bool> actionsDone;   // the current step's timed actions already applied
    nlohmann::json state;            // the current step's state with the actions applied so far
    std::string file = "tour.json";  // where "save tour" writes
};

}  // namespace pl::app
