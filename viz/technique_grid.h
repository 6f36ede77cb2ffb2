// The (s,t) technique grid: rows are path lengths k = 1..K, columns
// s = 0..k+1 (t = k+1-s). Each cell shows that technique's weighted image,
// unweighted image or mean MIS weight (viridis, with a 0..1 legend), an
// on/off box, and is hatched grey when the scene makes the technique
// impossible. Rows no enabled technique covers are flagged, with a warning
// line under the grid. With vertex merging a last column holds each length's
// merging cell (all merges of length k, k >= 2).
#pragma once
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>
#include "canvas.h"
#include "session/render_session.h"
#include "tone_map.h"

namespace pl::viz {

inline const Colour kDisabledCell{0.20f, 0.20f, 0.22f, 1.f};
inline const Colour kImpossibleCell{0.36f, 0.36f, 0.36f, 1.f};
inline const Colour kImpossibleHatch{0.46f, 0.46f, 0.46f, 1.f};
inline const Colour kGridBackground{0.10f, 0.10f, 0.11f, 1.f};

const char* techniqueImageName(Film::TechniqueImage kind);  // "weighted", "unweighted", "weight"
bool parseTechniqueImage(const std::string& name, Film::TechniqueImage& out);

struct GridLayout {
    int maxLength = 0;
    bool mergeColumn = false;  // a last column of merging cells
    int thumbWidth = 0, thumbHeight = 0;
    float cellWidth = 0, cellHeight = 0, gap = 6;
    float headerWidth = 0, headerHeight = 0, titleHeight = 0;
    float textScale = 2;   // Canvas text scale; every fixed size scales with it (textScale / 2)
    Rect warning, legend;  // the legend under the title, above the cells (visible without scrolling)
    int width = 0, height = 0;

    Rect cell(int k, int s) const;
    Rect thumbnail(int k, int s) const;  // thumbWidth x thumbHeight, whole pixels
    Rect checkbox(int k, int s) const;
    Rect rowHeader(int k) const;
    Rect columnHeader(int s) const;
    int mergeIndex() const { return maxLength + 2; }  // the merge column's index for cell(), thumbnail()
};
GridLayout gridLayout(int maxLength, int thumbWidth, int thumbHeight, bool legend, float textScale = 2,
                      bool mergeColumn = false);

struct GridHit {
    enum Kind { None, Cell, Checkbox, Row, Column } kind = None;
    int s = -1, t = -1, k = -1;  // a merging cell: s = -1, t = k + 2 (Technique::mergeCell)
    bool merge = false;
};
GridHit gridHit(const GridLayout& layout, glm::vec2 p);

class TechniqueGrid {
public:
    // Tone maps and uploads the thumbnails (weights through viridis).
    void update(const std::vector<TechniqueSnapshot>& thumbnails, const ToneMap& tm);
    void clear() { textures_.clear(); }
    // `plan`: the techniques as the user set them (possible / enabled / reason).
    void draw(Canvas& c, const GridLayout& layout, const TechniquePlan& plan, Film::TechniqueImage kind,
              const std::string& title, std::optional<Technique> highlight) const;

private:
    void drawMergeColumn(Canvas& c, const GridLayout& l, const TechniquePlan& plan,
                         std::optional<Technique> highlight) const;
    std::map<std::pair<int, int>, std::unique_ptr<Texture>> textures_;
};

// A row / column / diagonal header's click on `list`: every technique off when
// any possible one is on, else every one on.
TechniqueMask headerToggle(const TechniqueMask& mask, const TechniquePlan& plan, const std::vector<Technique>& list);
// What that click does: "2 of 4 possible on: click switches them off".
std::string headerToggleText(const TechniqueMask& mask, const TechniquePlan& plan, const std::vector<Technique>& list);

// "no enabled technique samples k = 3, 5: their light is missing", or "".
std::string uncoveredWarning(const TechniquePlan& plan);

}  // namespace pl::viz
