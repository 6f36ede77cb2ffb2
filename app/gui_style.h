// Fonts and colours of the GUI: DejaVu Sans when installed (fonts-dejavu-core),
// else Dear ImGui's built-in font, all sizes scaled for projectors.
#pragma once

namespace pl::app {

void setupImGuiStyle(float scale);

}  // namespace pl::app
