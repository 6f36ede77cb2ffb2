#include "gui_presentation.h"
#include <algorithm>

namespace pl::app {

std::string panelWindowTitle(const std::string& panel) {
    static const std::map<std::string, std::string> titles{
        {"render", "Render"},   {"controls", "Controls"},        {"scene", "Scene"},
        {"grid", "Techniques"}, {"inspector", "Path inspector"}, {"error", "Error vs time"}};
    auto it = titles.find(panel);
    return it == titles.end() ? "" : it->second;
}

std::map<std::string, WindowLayout> presentationLayout(const std::vector<std::string>& panels,
                                                       const std::vector<std::string>& focus, glm::vec2 d,
                                                       float bandHeight) {
    std::vector<std::string> big, side;
    for (const std::string& p : focus)
        if (!panelWindowTitle(p).empty()) big.push_back(p);
    for (const std::string& p : panels)
        if (!panelWindowTitle(p).empty() && std::find(big.begin(), big.end(), p) == big.end()) side.push_back(p);
    if (big.empty() && !side.empty()) {
        big.push_back(side.front());
        side.erase(side.begin());
    }
    const float top = std::max(d.y * 0.3f, d.y - bandHeight);
    const float sideW = side.empty() ? 0.f : std::round(d.x * 0.24f);
    const float bigW = (d.x - sideW) / float(std::max<size_t>(1, big.size()));
    std::map<std::string, WindowLayout> out;
    for (size_t i = 0; i < big.size(); ++i) out[panelWindowTitle(big[i])] = {{float(i) * bigW, 0.f}, {bigW, top}, true};
    const float sideH = side.empty() ? 0.f : top / float(side.size());
    for (size_t i = 0; i < side.size(); ++i)
        out[panelWindowTitle(side[i])] = {{d.x - sideW, float(i) * sideH}, {sideW, sideH}, true};
    return out;
}

}  // namespace pl::app
