// The Compare window: frozen images of earlier configurations (the render,
// or the technique opened large) side by side with the live one, and their
// difference (viz/difference_view.h). Freeze balance, switch to power, and
// both stand next to each other while the new one converges.
#pragma once
#include <memory>
#include <string>
#include <vector>
#include "session/render_session.h"
#include "viz/gl_resources.h"
#include "viz/tone_map.h"

namespace pl::app {

class Comparison {
public:
    static constexpr size_t kMaxFrozen = 4;
    // Keeps a copy of `image` under `label` (the oldest goes beyond kMaxFrozen).
    // `technique`: a technique image (compared with the live technique image), else the render.
    void freeze(const std::string& label, const Image& image, bool technique);
    bool empty() const { return frozen_.empty(); }
    size_t size() const { return frozen_.size(); }
    const std::string& label(size_t i) const { return frozen_[i].label; }
    struct Live {
        const Image* image = nullptr;  // none: not available now
        std::string label;
    };
    // Draws the window (Dear ImGui) while `open`: the selected frozen image,
    // the live one of its kind (the render or the technique opened large) and their difference.
    void window(bool* open, const Live& render, const Live& technique, const viz::ToneMap& tm);

private:
    struct Frozen {
        std::string label;
        Image image;
        bool technique = false;
        std::unique_ptr<viz::Texture> texture;
    };
    void image(const viz::Texture& t, float width, const char* caption);
    std::vector<Frozen> frozen_;
    size_t selected_ = 0;
    bool difference_ = true, techniqueImages_ = false;
    float diffExposure_ = 0.f;
    viz::Texture live_, diff_;
    uint64_t uploads_ = 0;
};

}  // namespace pl::app
