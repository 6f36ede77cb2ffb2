// The GUI's side of the comparison (gui_compare.h): what is frozen, what is live.
#include "gui_app.h"
#include "viz/technique_grid.h"

namespace pl::app {

// The technique opened large if there is one, and the render in any case.
void GuiApp::freezeForComparison() {
    const SessionSnapshot& s = *snap_;
    const std::string spp = std::to_string(s.stats.spp) + " spp";
    compare_.freeze(configurationLabel(s.settings) + ", " + spp, s.image, false);
    if (st_.largeTechnique && s.large && s.large->st == *st_.largeTechnique)
        compare_.freeze(techniqueName(s.large->st) + " " + viz::techniqueImageName(s.large->kind) + " " +
                            configurationLabel(s.settings) + ", " + std::to_string(s.techniqueSpp) + " spp",
                        s.large->image, true);
    showCompare_ = true;
    status("frozen for comparison: " + compare_.label(compare_.size() - 1));
}

void GuiApp::compareWindow() {
    const SessionSnapshot& s = *snap_;
    Comparison::Live render{&s.image, configurationLabel(s.settings) + ", " + std::to_string(s.stats.spp) + " spp"};
    Comparison::Live technique;
    if (s.large)
        technique = {&s.large->image, techniqueName(s.large->st) + " " + viz::techniqueImageName(s.large->kind) + ", " +
                                          std::to_string(s.techniqueSpp) + " spp"};
    compare_.window(&showCompare_, render, technique, st_.toneMap);
}

}  // namespace pl::app
