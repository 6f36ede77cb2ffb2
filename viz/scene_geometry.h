// The renderer's scene as triangles on the GPU, in flat material colours:
// meshes as they are, spheres tessellated, emitters in their light colour.
// Drawn with a head-light shading term (|cos| to the viewer) so that faces
// stay distinguishable; with `cutaway`, faces turned away from the viewer are
// skipped, so one sees into a closed room (the Cornell box) from outside.
#pragma once
#include <memory>
#include "gl_resources.h"
#include "renderer/scene.h"

namespace pl::viz {

// The flat display colour (sRGB-encoded) of a material or an emitter.
Rgb materialColour(const Material& m);
Rgb emitterColour(const Rgb& emission);

class SceneGeometry {
public:
    explicit SceneGeometry(const Scene& scene);
    ~SceneGeometry();
    SceneGeometry(const SceneGeometry&) = delete;
    SceneGeometry& operator=(const SceneGeometry&) = delete;
    void draw(const glm::mat4& viewProj, const Vec3& eye, bool cutaway) const;
    size_t triangleCount() const { return count_ / 3; }

private:
    std::unique_ptr<ShaderProgram> shader_;
    GLuint vao_ = 0, vbo_ = 0;
    size_t count_ = 0;
};

}  // namespace pl::viz
