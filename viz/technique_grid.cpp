#include "technique_grid.h"
#include <cmath>
#include "legend.h"

namespace pl::viz {

const char* techniqueImageName(Film::TechniqueImage kind) {
    switch (kind) {
    case Film::TechniqueImage::Weighted: return "weighted";
    case Film::TechniqueImage::Unweighted: return "unweighted";
    case Film::TechniqueImage::Weight: return "weight";
    }
    return "?";
}

bool parseTechniqueImage(const std::string& name, Film::TechniqueImage& out) {
    for (auto k : {Film::TechniqueImage::Weighted, Film::TechniqueImage::Unweighted, Film::TechniqueImage::Weight})
        if (name == techniqueImageName(k)) {
            out = k;
            return true;
        }
    return false;
}

namespace {
const Colour kText{0.92f, 0.92f, 0.92f, 1.f};
const Colour kWarn{1.f, 0.42f, 0.35f, 1.f};
const float kLabelStrip = 22.f;
}  // namespace

GridLayout gridLayout(int maxLength, int thumbWidth, int thumbHeight, bool legend, float textScale, bool mergeColumn) {
    GridLayout l;
    const float u = textScale / 2.f;  // sizes below are at text scale 2
    const float th = Canvas::textHeight(textScale);
    l.maxLength = maxLength;
    l.mergeColumn = mergeColumn;
    l.thumbWidth = thumbWidth;
    l.thumbHeight = thumbHeight;
    l.textScale = textScale;
    l.gap = std::round(6.f * u);
    l.cellWidth = std::max(float(thumbWidth), std::ceil(Canvas::textWidth("10,10", textScale) + 26.f * u));
    l.cellHeight = float(thumbHeight) + std::ceil(th + 4.f * u);
    l.headerWidth = std::ceil(Canvas::textWidth("k=10", textScale) + 16.f * u);
    float y = std::ceil(th + 10.f * u);  // the title
    const int columns = maxLength + 2 + (mergeColumn ? 1 : 0);
    l.width = int(std::ceil(l.headerWidth + columns * (l.cellWidth + l.gap) + l.gap));
    if (legend) {
        const float x0 = Canvas::textWidth("mean MIS weight", textScale) + 24.f * u;  // its title left of the bar
        l.legend = {x0, y + 4.f * u, x0 + 300.f * u, y + 18.f * u};
        y = l.legend.y1 + 4.f * u + th + 6.f * u;
        l.width = std::max(l.width, int(std::ceil(l.legend.x1 + 30.f * u)));
    }
    l.titleHeight = y;
    l.headerHeight = y + std::ceil(th + 8.f * u);
    y = l.headerHeight + maxLength * (l.cellHeight + l.gap) + 4.f * u;
    l.warning = {8.f * u, y, float(l.width) - 8.f * u, y + th + 6.f * u};
    l.height = int(std::ceil(l.warning.y1 + 6.f * u));
    l.width = std::max(l.width, int(560 * u));
    return l;
}

Rect GridLayout::cell(int k, int s) const {
    float x = headerWidth + float(s) * (cellWidth + gap) + gap;
    float y = headerHeight + float(k - 1) * (cellHeight + gap);
    return {x, y, x + cellWidth, y + cellHeight};
}

Rect GridLayout::thumbnail(int k, int s) const {
    Rect c = cell(k, s);
    float x = std::floor(c.x0 + (cellWidth - float(thumbWidth)) * 0.5f);
    return {x, c.y0, x + float(thumbWidth), c.y0 + float(thumbHeight)};
}

Rect GridLayout::checkbox(int k, int s) const {
    Rect c = cell(k, s);
    const float u = textScale / 2.f, side = std::round(16.f * u);
    return {c.x1 - side - 2.f * u, c.y1 - side - 3.f * u, c.x1 - 2.f * u, c.y1 - 3.f * u};
}

Rect GridLayout::rowHeader(int k) const {
    Rect c = cell(k, 0);
    return {4.f * textScale / 2.f, c.y0, headerWidth, c.y1};
}

Rect GridLayout::columnHeader(int s) const {
    Rect c = cell(1, s);
    return {c.x0, titleHeight, c.x1, headerHeight - 2.f};
}

GridHit gridHit(const GridLayout& l, glm::vec2 p) {
    GridHit h;
    for (int k = 1; k <= l.maxLength; ++k) {
        if (l.rowHeader(k).contains(p.x, p.y)) return {GridHit::Row, -1, -1, k};
        for (int s = 0; s <= k + 1; ++s) {
            if (!l.cell(k, s).contains(p.x, p.y)) continue;
            Rect cb = l.checkbox(k, s);
            Rect grow{cb.x0 - 3, cb.y0 - 3, cb.x1 + 3, cb.y1 + 3};
            return {grow.contains(p.x, p.y) ? GridHit::Checkbox : GridHit::Cell, s, k + 1 - s, k};
        }
    }
    for (int s = 0; s <= l.maxLength + 1; ++s)
        if (l.columnHeader(s).contains(p.x, p.y)) return {GridHit::Column, s, -1, -1};
    for (int k = 2; l.mergeColumn && k <= l.maxLength; ++k) {
        if (!l.cell(k, l.mergeIndex()).contains(p.x, p.y)) continue;
        Rect cb = l.checkbox(k, l.mergeIndex());
        Rect grow{cb.x0 - 3, cb.y0 - 3, cb.x1 + 3, cb.y1 + 3};
        return {grow.contains(p.x, p.y) ? GridHit::Checkbox : GridHit::Cell, -1, k + 2, k, true};
    }
    return h;
}

void TechniqueGrid::update(const std::vector<TechniqueSnapshot>& thumbs, const ToneMap& tm) {
    std::map<std::pair<int, int>, std::unique_ptr<Texture>> next;
    for (const TechniqueSnapshot& t : thumbs) {
        auto key = std::make_pair(t.st.s, t.st.t);
        auto it = textures_.find(key);
        std::unique_ptr<Texture> tex = it != textures_.end() ? std::move(it->second) : std::make_unique<Texture>();
        tex->upload(t.kind == Film::TechniqueImage::Weight ? weightColours(t.image) : toneMap(t.image, tm), true);
        next[key] = std::move(tex);
    }
    textures_ = std::move(next);
}

namespace {
int possibleOn(const TechniqueMask& mask, const TechniquePlan& plan, const std::vector<Technique>& list,
               int* possible) {
    int on = 0;
    *possible = 0;
    for (const Technique& t : list)
        if (t.merge ? plan.mergePossible() : plan.info(t.s, t.t).possible) {
            ++*possible;
            on += mask.enabled(t) ? 1 : 0;
        }
    return on;
}
}  // namespace

TechniqueMask headerToggle(const TechniqueMask& mask, const TechniquePlan& plan, const std::vector<Technique>& list) {
    int possible = 0;
    const bool anyOn = possibleOn(mask, plan, list, &possible) > 0;
    TechniqueMask out = mask;
    for (const Technique& t : list) out.set(t, !anyOn);
    return out;
}

std::string headerToggleText(const TechniqueMask& mask, const TechniquePlan& plan, const std::vector<Technique>& list) {
    int possible = 0;
    const int on = possibleOn(mask, plan, list, &possible);
    return std::to_string(on) + " of " + std::to_string(possible) + " possible on: click switches them " +
           (on > 0 ? "off" : "on");
}

std::string uncoveredWarning(const TechniquePlan& plan) {
    std::vector<int> ks = plan.uncoveredLengths();
    if (ks.empty()) return "";
    std::string list;
    for (size_t i = 0; i < ks.size(); ++i) list += (i ? ", " : "") + std::to_string(ks[i]);
    return "no enabled technique samples k = " + list + ": " + (ks.size() > 1 ? "their" : "its") +
           " light is missing (biased image)";
}

// The merging cells, k = 2..K, in the last column (vertex_merging.h).
void TechniqueGrid::drawMergeColumn(Canvas& c, const GridLayout& l, const TechniquePlan& plan,
                                    std::optional<Technique> highlight) const {
    const float ts = l.textScale, u = ts / 2.f;
    Rect h = l.columnHeader(l.mergeIndex());
    c.text(h.x0 + (h.width() - Canvas::textWidth("merge", ts)) * 0.5f, h.y0 + 4.f * u, "merge", ts, kText);
    for (int k = 2; k <= l.maxLength; ++k) {
        const Technique m = Technique::mergeCell(k);
        Rect cell = l.cell(k, l.mergeIndex()), thumb = l.thumbnail(k, l.mergeIndex());
        c.rect(cell, Colour(0.14f, 0.14f, 0.15f, 1.f));
        auto it = textures_.find({m.s, m.t});
        if (!plan.mergePossible()) {
            c.rect(thumb, kImpossibleCell);
        } else if (!plan.mergeEnabled(k)) {
            c.rect(thumb, kDisabledCell);
            c.text(thumb.x0 + (thumb.width() - Canvas::textWidth("off", ts)) * 0.5f,
                   thumb.y0 + (thumb.height() - Canvas::textHeight(ts)) * 0.5f, "off", ts,
                   Colour(0.55f, 0.55f, 0.58f, 1.f));
        } else if (it != textures_.end()) {
            c.image(it->second->id(), thumb);
        } else {
            c.rect(thumb, Colour(0.f, 0.f, 0.f, 1.f));
        }
        c.text(cell.x0 + 3.f * u, thumb.y1 + 2.f * u, "m" + std::to_string(k), ts, kText);  // as in --techniques
        if (plan.mergePossible()) {  // the on/off box, as an (s,t) cell's (TechniqueMask mN)
            Rect cb = l.checkbox(k, l.mergeIndex());
            c.rect(cb, Colour(0.05f, 0.05f, 0.05f, 1.f));
            c.rectOutline(cb, 1.5f, kText);
            if (plan.mergeEnabled(k))
                c.rect({cb.x0 + 4 * u, cb.y0 + 4 * u, cb.x1 - 4 * u, cb.y1 - 4 * u}, Colour(0.35f, 0.85f, 0.4f, 1.f));
        }
        if (highlight && *highlight == m) c.rectOutline(cell, 3.f, Colour(1.f, 0.9f, 0.2f, 1.f));
    }
}

void TechniqueGrid::draw(Canvas& c, const GridLayout& l, const TechniquePlan& plan, Film::TechniqueImage kind,
                         const std::string& title, std::optional<Technique> highlight) const {
    const float ts = l.textScale, u = ts / 2.f;
    c.rect({0, 0, float(l.width), float(l.height)}, kGridBackground);
    c.text(8.f * u, 5.f * u, title, ts, kText);
    std::vector<int> uncovered = plan.uncoveredLengths();
    for (int s = 0; s <= l.maxLength + 1; ++s) {
        Rect h = l.columnHeader(s);
        std::string text = "s=" + std::to_string(s);
        c.text(h.x0 + (h.width() - Canvas::textWidth(text, ts)) * 0.5f, h.y0 + 4.f * u, text, ts, kText);
    }
    for (int k = 1; k <= l.maxLength; ++k) {
        Rect h = l.rowHeader(k);
        bool bad = std::find(uncovered.begin(), uncovered.end(), k) != uncovered.end();
        c.text(h.x0 + 4.f * u, h.y0 + (h.height() - Canvas::textHeight(ts)) * 0.5f, "k=" + std::to_string(k), ts,
               bad ? kWarn : kText);
        for (int s = 0; s <= k + 1; ++s) {
            const int t = k + 1 - s;
            const TechniqueInfo& info = plan.info(s, t);
            Rect cell = l.cell(k, s), thumb = l.thumbnail(k, s);
            c.rect(cell, Colour(0.14f, 0.14f, 0.15f, 1.f));
            if (!info.possible) {
                // Impossible for this scene: hatched grey.
                c.rect(thumb, kImpossibleCell);
                c.pushClip(thumb);
                for (float x = thumb.x0 - thumb.height(); x < thumb.x1; x += 10.f * u)
                    c.line({x, thumb.y1}, {x + thumb.height(), thumb.y0}, 3.f, kImpossibleHatch);
                c.popClip();
            } else if (!info.enabled) {
                c.rect(thumb, kDisabledCell);
                c.text(thumb.x0 + (thumb.width() - Canvas::textWidth("off", ts)) * 0.5f,
                       thumb.y0 + (thumb.height() - Canvas::textHeight(ts)) * 0.5f, "off", ts,
                       Colour(0.55f, 0.55f, 0.58f, 1.f));
            } else {
                auto it = textures_.find({s, t});
                if (it != textures_.end()) {
                    c.image(it->second->id(), thumb);
                } else {
                    c.rect(thumb, Colour(0.f, 0.f, 0.f, 1.f));
                    c.text(thumb.x0 + 4.f * u, thumb.y0 + 4.f * u, "...", ts, kText);
                }
            }
            std::string name = std::to_string(s) + "," + std::to_string(t);
            c.text(cell.x0 + 3.f * u, thumb.y1 + 2.f * u, name, ts,
                   info.possible ? kText : Colour(0.6f, 0.6f, 0.6f, 1.f));
            if (info.possible) {
                Rect cb = l.checkbox(k, s);
                c.rect(cb, Colour(0.05f, 0.05f, 0.05f, 1.f));
                c.rectOutline(cb, 1.5f, kText);
                if (info.enabled)
                    c.rect({cb.x0 + 4 * u, cb.y0 + 4 * u, cb.x1 - 4 * u, cb.y1 - 4 * u},
                           Colour(0.35f, 0.85f, 0.4f, 1.f));
            }
            if (highlight && highlight->s == s && highlight->t == t)
                c.rectOutline(cell, 3.f, Colour(1.f, 0.9f, 0.2f, 1.f));
        }
    }
    if (l.mergeColumn) drawMergeColumn(c, l, plan, highlight);
    std::string warn = uncoveredWarning(plan);
    if (!warn.empty()) c.text(l.warning.x0, l.warning.y0 + 3.f * u, warn, ts, kWarn);
    if (kind == Film::TechniqueImage::Weight && l.legend.width() > 0)
        drawLegend(c, l.legend, "mean MIS weight", weightTicks(), ts);
}

}  // namespace pl::viz
