// The scene view: the scene rasterised from a free orbit camera (flat
// material colours, emitters in their light colour), the render camera's
// frustum and the lights, and, for the path inspector, one sample's light
// subpath (orange) and eye subpath (blue) with labelled vertices y0.., z0..,
// each technique's connecting segment coloured by its MIS weight (viridis)
// and blocked shadow rays dashed; for vertex merging, the stored light
// vertices and the merge radius (merge_overlay.h).
#pragma once
#include <memory>
#include <optional>
#include <vector>
#include "canvas.h"
#include "lobe_view.h"
#include "merge_overlay.h"
#include "orbit_camera.h"
#include "path_steps.h"
#include "scene_geometry.h"

namespace pl::viz {

inline const Colour kLightPathColour{1.0f, 0.55f, 0.10f, 1.f};
inline const Colour kEyePathColour{0.25f, 0.65f, 1.0f, 1.f};
inline const Colour kMergePathColour{0.85f, 0.45f, 1.0f, 0.9f};  // merged light subpaths (vertex merging)
inline const Colour kBlockedColour{0.85f, 0.85f, 0.85f, 1.f};
inline const Colour kSceneBackground{0.16f, 0.16f, 0.18f, 1.f};

struct SceneViewOptions {
    bool cutaway = true;  // skip faces turned away (see into closed rooms)
    bool frustum = true;  // the render camera
    bool legend = true;   // the MIS-weight legend when a path is shown
};

struct PathOverlay {
    const PathRecord* record = nullptr;
    const PathReveal* reveal = nullptr;  // null: everything
    std::optional<Technique> highlight;  // hovered grid cell or table row
    bool labels = true;
    const LobeOverlay* lobe = nullptr;    // the lobe at a selected vertex (lobe_view.h)
    const MergeOverlay* merge = nullptr;  // the merge radius at the inspected eye vertices (merge_overlay.h)
};

// Where the overlay went on screen (hit tests; tests compare it with the record).
struct ProjectedPath {
    std::vector<std::optional<glm::vec2>> light, eye;
    struct Segment {
        int technique;  // index into PathRecord::techniques
        glm::vec2 a, b;
    };
    std::vector<Segment> connections;
    std::vector<float> mergeDiscRadii;  // pixels, per merge point (drawMergeDiscs)
    std::optional<int> techniqueNear(glm::vec2 p, float radius) const;
};

class SceneView {
public:
    void setScene(std::shared_ptr<const Scene> scene);  // rebuilds the GPU copy when it changes
    const Scene* scene() const { return scene_.get(); }
    // The stored light vertices drawn as points (null: none); uploads when changed.
    void setLightVertices(std::shared_ptr<const LightVertexCloud> cloud, LightVertexColouring colouring);
    const LightVertexCloud* lightVertices() const { return points_ ? points_->cloud() : nullptr; }

    static glm::mat4 viewProjection(const OrbitCamera& cam, const Rect& area);
    // Screen position of p in `area`; nullopt behind the camera.
    static std::optional<glm::vec2> project(const glm::mat4& viewProj, const Rect& area, const Vec3& p);

    // Draws into `area` of the bound framebuffer (fbHeight rows): the 3D part
    // at once, the overlay into `canvas` (drawn by canvas.end()). Nothing else
    // may be drawn into `area` with the canvas before this call.
    ProjectedPath draw(Canvas& canvas, const Rect& area, int fbHeight, const OrbitCamera& cam,
                       const SceneViewOptions& options, const PathOverlay& overlay) const;

private:
    std::shared_ptr<const Scene> scene_;
    std::unique_ptr<SceneGeometry> geometry_;
    std::unique_ptr<LightVertexPoints> points_;  // created with the first cloud
};

}  // namespace pl::viz
