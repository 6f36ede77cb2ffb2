// The path inspector's tables: every vertex of both subpaths and every
// technique the renderer evaluated, as text cells with the renderer's own
// numbers (PathRecord), shared by the GUI (Dear ImGui tables) and the
// headless inspector panel (drawTable).
#pragma once
#include <string>
#include <vector>
#include "canvas.h"
#include "renderer/path_record.h"

namespace pl::viz {

struct TextTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
};

TextTable vertexTable(const PathRecord& rec);
// `row` -> index into rec.techniques: one row per evaluated technique.
TextTable techniqueTable(const PathRecord& rec);
// The competing techniques' densities p_j (j = 0..k+1) of technique row `index`.
std::string densityList(const TechniqueRecord& t);

// Draws the table with its top-left corner at (x, y); rows in `highlight`
// get a light background. Returns the height used.
float drawTable(Canvas& c, float x, float y, const TextTable& table, float scale, int highlightRow = -1,
                const Colour& text = Colour(0.92f, 0.92f, 0.92f, 1.f));

}  // namespace pl::viz
