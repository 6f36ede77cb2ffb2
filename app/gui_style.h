// Fonts and colours of the GUI: DejaVu Sans (fonts-dejavu-core, the font viz/
// draws with too), all sizes scaled with the window and the requested UI scale.
#pragma once

namespace pl::app {

// The scale the window is drawn at: the requested UI scale times the
// window's size against the 1600x1000 default (the smaller ratio, at least
// 0.8), so that fonts, widgets and panels follow the window.
float effectiveUiScale(float requested, float displayWidth, float displayHeight);

void setupImGuiStyle(float scale);

// Rebuilds the style and the font atlas when the effective scale of the
// display changed by more than 3 %; call before the backends' NewFrame.
// `backendReady`: the OpenGL 3 backend runs (its font texture is replaced).
class UiScaler {
public:
    explicit UiScaler(float requested) : requested_(requested > 0.f ? requested : 1.f) {}
    bool update(float displayWidth, float displayHeight, bool backendReady);
    float scale() const { return applied_; }

private:
    float requested_, applied_ = 0.f;
};

}  // namespace pl::app
