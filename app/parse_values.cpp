#include "parse_values.h"
#include <cstdio>
#include <stdexcept>

namespace pl::app {

// Both read "integer, separator, integer" and nothing after it: sscanf
// matches a fourth field only when there is trailing text.
Extent parseSize(const std::string& text, const std::string& option) {
    Extent e;
    char x = 0, extra = 0;
    if (std::sscanf(text.c_str(), "%d%c%d%c", &e.width, &x, &e.height, &extra) != 3 || (x != 'x' && x != 'X') ||
        e.width < 1 || e.height < 1 || e.width > 16384 || e.height > 16384)
        throw std::invalid_argument(option + ": expected WxH with 1..16384, got '" + text + "'");
    return e;
}

glm::ivec2 parsePixel(const std::string& text, const std::string& option) {
    glm::ivec2 p(0);
    char comma = 0, extra = 0;
    if (std::sscanf(text.c_str(), "%d%c%d%c", &p.x, &comma, &p.y, &extra) != 3 || comma != ',')
        throw std::invalid_argument(option + ": expected X,Y, got '" + text + "'");
    return p;
}

}  // namespace pl::app
