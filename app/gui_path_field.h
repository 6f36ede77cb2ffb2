// The Controls field for a light path expression (`--paths`, renderer/path_expression.h):
// the render and the technique images keep only the paths of the class.
#pragma once
#include <string>
#include "renderer/render_settings.h"

namespace pl::app {

// Edits `field`; on release a valid expression (or an empty field: every path)
// goes into s.paths and true is returned; a bad one leaves s alone and
// puts its one-line error into `error`.
bool pathExpressionField(std::string& field, RenderSettings& s, std::string& error);

}  // namespace pl::app
