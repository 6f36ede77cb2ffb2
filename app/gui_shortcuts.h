// The GUI's keyboard shortcuts, listed once for the help window and the README.
#pragma once
#include <vector>

namespace pl::app {

struct Shortcut {
    const char* keys;
    const char* action;
};

const std::vector<Shortcut>& shortcutList();

}  // namespace pl::app
