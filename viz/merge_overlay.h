// Vertex merging in the scene view: the light vertices one iteration stored
// (session/light_vertex_view.h) as points, depth-tested against the scene and
// coloured by depth y1, y2, y3, y4+ (or by the hue of their throughput), and,
// at the inspected eye vertices, the merge radius r as a disc in the
// surface's tangent plane with the light vertices the store's query found
// inside it drawn large. Every position, radius and count is the session's.
#pragma once
#include <memory>
#include <string>
#include <vector>
#include "canvas.h"
#include "session/light_vertex_view.h"

namespace pl::viz {

enum class LightVertexColouring { Depth, Throughput };
const char* lightVertexColouringName(LightVertexColouring c);                     // "depth", "throughput"
bool parseLightVertexColouring(const std::string& s, LightVertexColouring& out);  // false: unknown

inline const Colour kMergeDiscColour{1.0f, 0.3f, 0.7f, 1.f};
inline const Colour kMergeFoundOutline{1.f, 1.f, 1.f, 1.f};

// y1, y2, y3 and y4 and deeper, distinct from the subpath colours.
Colour depthColour(int depth);
// The throughput's hue: beta over its largest component, display-encoded.
Colour throughputColour(const Rgb& beta);
Colour lightVertexColour(const LightVertexPoint& v, LightVertexColouring c);
// Points of 1 to 3 pixels, smaller the more there are in view (a dense cloud
// still shows where it is denser): the whole pixels of sqrt(area / (4 count)).
float lightVertexPointSize(size_t count, const Rect& area);

// The cloud on the GPU, drawn as points of `pointSize` pixels (3D pass, with depth).
class LightVertexPoints {
public:
    LightVertexPoints();
    ~LightVertexPoints();
    LightVertexPoints(const LightVertexPoints&) = delete;
    LightVertexPoints& operator=(const LightVertexPoints&) = delete;
    // Uploads when the cloud or the colouring changed.
    void set(std::shared_ptr<const LightVertexCloud> cloud, LightVertexColouring colouring);
    const LightVertexCloud* cloud() const { return cloud_.get(); }
    LightVertexColouring colouring() const { return colouring_; }
    // Each point moved towards the viewer by `lift` (world units) so that it
    // wins the depth test against the surface it lies on; a point whose lit
    // side faces away from the viewer is not drawn.
    void draw(const glm::mat4& viewProj, const Vec3& eye, float lift, float pointSize) const;

private:
    std::unique_ptr<ShaderProgram> shader_;
    GLuint vao_ = 0, vbo_ = 0;
    size_t count_ = 0;
    std::shared_ptr<const LightVertexCloud> cloud_;
    LightVertexColouring colouring_ = LightVertexColouring::Depth;
};

struct MergeOverlay {
    const MergeQueryResult* merges = nullptr;  // null: no discs
    std::vector<Vec3> normals;                 // the surface normal at each merge point (query.at's order)
    int only = -1;                             // >= 0: only this merge point (index into query.at)
    LightVertexColouring colouring = LightVertexColouring::Depth;
    bool labels = true;
};

// The discs and the found vertices (2D overlay, on top of everything).
// Returns the discs' projected radii in pixels (tests compare them with the
// closed form), one per merge point (0 where it is behind the camera or not shown).
std::vector<float> drawMergeDiscs(Canvas& canvas, const glm::mat4& viewProj, const Rect& area,
                                  const MergeOverlay& overlay);

// The legend of the cloud and the discs: what the colours mean, the counts and r.
void drawMergeLegend(Canvas& canvas, const Rect& area, const LightVertexCloud* cloud, const MergeOverlay& overlay,
                     LightVertexColouring colouring);

}  // namespace pl::viz
