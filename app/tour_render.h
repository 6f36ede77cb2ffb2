// A step's state rendered without a window: the scene loaded at a given size
// and the progressive renderer run for a number of samples per pixel (fixed
// seed: the same images on every run and thread count).
#pragma once
#include <memory>
#include "renderer/progressive_renderer.h"
#include "renderer/scene.h"
#include "tour_state.h"

namespace pl::app {

struct StepRender {
    Scene scene;
    std::unique_ptr<ProgressiveRenderer> renderer;
    const Film& film() const { return renderer->film(); }
    const TechniquePlan& plan() const { return renderer->integrator().plan(); }
};

// width, height 0: the state's size, else the scene's. Throws std::runtime_error
// with one line (unknown scene, bad file).
std::unique_ptr<StepRender> renderStep(const StepSetup& setup, int width, int height, int spp, bool techniqueImages,
                                       int threads = 0);

// A claim's reference at width x height: "analytic" the scene's closed form,
// "converged" BPT (power heuristic, every technique) at referenceSpp with a
// seed independent of the measured renders'.
Image referenceImage(const std::string& reference, int referenceSpp, const StepSetup& base, int width, int height,
                     int threads = 0);

// The film's image kind by its name (weighted, unweighted, weight).
Film::TechniqueImage techniqueImageKind(const std::string& name);

}  // namespace pl::app
