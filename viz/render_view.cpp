#include "render_view.h"
#include <algorithm>
#include <cmath>
#include "legend.h"

namespace pl::viz {

void RenderView::update(const Image& img, const ToneMap& tm) {
    displayed_ = toneMap(img, tm);
    if (displayed_.width > 0) texture_.upload(displayed_, true);
}

void RenderView::show(const Rgba8Image& pixels) {
    displayed_ = pixels;
    if (displayed_.width > 0) texture_.upload(displayed_, true);
}

float RenderView::effectiveZoom(const Rect& area, const ImageViewport& vp) const {
    if (vp.zoom > 0.f || displayed_.width == 0) return vp.zoom > 0.f ? vp.zoom : 1.f;
    return std::min(area.width() / float(displayed_.width), area.height() / float(displayed_.height));
}

Rect RenderView::imageRect(const Rect& area, const ImageViewport& vp) const {
    const float z = effectiveZoom(area, vp);
    glm::vec2 centre = vp.centre;
    if (centre.x < 0.f || centre.y < 0.f) centre = {displayed_.width * 0.5f, displayed_.height * 0.5f};
    const float cx = (area.x0 + area.x1) * 0.5f, cy = (area.y0 + area.y1) * 0.5f;
    // Whole screen pixels per image pixel edge keep 1:1 views exact.
    float x0 = std::round(cx - centre.x * z), y0 = std::round(cy - centre.y * z);
    return {x0, y0, x0 + displayed_.width * z, y0 + displayed_.height * z};
}

bool RenderView::toPixel(const Rect& area, const ImageViewport& vp, glm::vec2 s, int& x, int& y) const {
    if (displayed_.width == 0 || !area.contains(s.x, s.y)) return false;
    Rect r = imageRect(area, vp);
    float fx = (s.x - r.x0) / r.width() * displayed_.width, fy = (s.y - r.y0) / r.height() * displayed_.height;
    if (!(fx >= 0.f && fy >= 0.f && fx < displayed_.width && fy < displayed_.height)) return false;
    x = int(fx);
    y = int(fy);
    return true;
}

void RenderView::draw(Canvas& c, const Rect& area, const ImageViewport& vp, std::optional<glm::ivec2> selected) const {
    c.rect(area, Colour(0.10f, 0.10f, 0.11f, 1.f));
    if (displayed_.width == 0) {
        c.text(area.x0 + 8, area.y0 + 8, "no image yet", 2, Colour(0.8f, 0.8f, 0.8f, 1.f));
        return;
    }
    const float z = effectiveZoom(area, vp);
    // Nearest texels when magnified (pixels stay visible), linear when reduced.
    glBindTexture(GL_TEXTURE_2D, texture_.id());
    GLint filter = z >= 1.f ? GL_NEAREST : GL_LINEAR;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    Rect r = imageRect(area, vp);
    c.pushClip(area);
    c.image(texture_.id(), r);
    if (selected) {
        float s = std::max(z, 7.f);
        float px = r.x0 + (selected->x + 0.5f) * z, py = r.y0 + (selected->y + 0.5f) * z;
        Rect m{px - s * 0.5f - 2, py - s * 0.5f - 2, px + s * 0.5f + 2, py + s * 0.5f + 2};
        c.rectOutline({m.x0 - 1, m.y0 - 1, m.x1 + 1, m.y1 + 1}, 1.f, Colour(0, 0, 0, 1));
        c.rectOutline(m, 2.f, Colour(1.f, 0.2f, 0.8f, 1.f));
    }
    c.popClip();
}

RenderPanelLayout renderPanelLayout(int w, int h, const std::vector<std::string>& info, const ToneMap& tm) {
    RenderPanelLayout l;
    const float lineH = Canvas::textHeight(2) + 4.f;
    const size_t infoLines = info.size();
    l.width = std::max(w, 420);
    for (const std::string& s : info) l.width = std::max(l.width, int(std::ceil(Canvas::textWidth(s, 2) + 16.f)));
    l.image = {float(l.width - w) * 0.5f, 0.f, float(l.width - w) * 0.5f + float(w), float(h)};
    l.info = {0.f, float(h) + 4.f, float(l.width), float(h) + 4.f + lineH * float(infoLines)};
    float y = l.info.y1;
    if (tm.mode == DisplayMode::FalseColour) {
        l.legend = {float(l.width) * 0.3f, y + 6.f, float(l.width) - 24.f, y + 22.f};
        y = l.legend.y1 + 4.f + Canvas::textHeight(2) + 8.f;
    }
    l.height = int(std::ceil(y + 4.f));
    return l;
}

void drawRenderPanel(Canvas& c, const RenderPanelLayout& l, const RenderView& view, const ImageViewport& vp,
                     const ToneMap& tm, const std::vector<std::string>& info, std::optional<glm::ivec2> selected) {
    c.rect({0, 0, float(l.width), float(l.height)}, Colour(0.10f, 0.10f, 0.11f, 1.f));
    view.draw(c, l.image, vp, selected);
    const float lineH = Canvas::textHeight(2) + 4.f;
    for (size_t i = 0; i < info.size(); ++i)
        c.text(8.f, l.info.y0 + 2.f + lineH * float(i), info[i], 2, Colour(0.92f, 0.92f, 0.92f, 1.f));
    if (tm.mode == DisplayMode::FalseColour)
        drawLegend(c, l.legend, "luminance", decadeTicks(tm.falseMin, tm.falseMax), 2);
}

}  // namespace pl::viz
