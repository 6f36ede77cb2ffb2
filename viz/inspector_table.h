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
// Vertex row `row` (light vertices, then eye vertices): pdfFwd and pdfRev in
// both measures, p_A = p_w |cos| / d^2 with the cosine at the vertex and the
// distance to the vertex it was (or would be) sampled from.
std::string densityMeasures(const PathRecord& rec, size_t row);
// "beta(y1)=0.5 x fs(y1)=(..) x G(y1,z2)=0.3 x ...": the factors whose product is f/p.
std::string factorList(const TechniqueRecord& t);
std::string factorList(const std::vector<FactorRecord>& factors);
// One row per merge (rec.merges): the eye vertex, the stored light vertex
// (its subpath, the pixel that traced it, its depth, position, distance),
// the merged path's class, f/p and its factors (kernel 1/(pi r^2 N_L)
// included), the weight used and the explicit one, w f/p.
TextTable mergeTable(const PathRecord& rec);
// The merged path's densities: the connections' p_j and the merges' p_merge(j).
std::string mergeDensityList(const MergeRecord& m);

// Draws the table with its top-left corner at (x, y); rows in `highlight`
// get a light background. Returns the height used.
float drawTable(Canvas& c, float x, float y, const TextTable& table, float scale, int highlightRow = -1,
                const Colour& text = Colour(0.92f, 0.92f, 0.92f, 1.f));

}  // namespace pl::viz
