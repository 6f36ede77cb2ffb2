// The path inspector's "lobe at" controls: a vertex of the inspected sample,
// the Phong exponent to draw its lobe with (changed live), and the density
// surface on/off; they hold the lobe the scene view draws (viz/lobe_view.h).
#pragma once
#include <string>
#include "renderer/path_record.h"
#include "renderer/scene.h"
#include "renderer/vertex_lobe.h"
#include "viz/lobe_view.h"

namespace pl::app {

class LobePicker {
public:
    // Draws the controls; rebuilds the lobe when they or the record change.
    void controls(const PathRecord& rec, const Scene& scene);
    const viz::LobeOverlay* overlay() const { return active_ ? &overlay_ : nullptr; }
    unsigned version() const { return version_; }  // changes whenever the drawing does

private:
    void rebuild(const PathRecord& rec, const Scene& scene);
    int vertex_ = -1;        // y0 .. y_{nL-1}, then z0 .. z_{nE-1}; -1: none
    float exponent_ = -1.f;  // < 0: the material's
    bool density_ = true, active_ = false;
    uint64_t sample_ = ~0ull;
    int pixelX_ = -1, pixelY_ = -1;
    Lobe lobe_;
    viz::LobeOverlay overlay_;
    unsigned version_ = 0;
};

}  // namespace pl::app
