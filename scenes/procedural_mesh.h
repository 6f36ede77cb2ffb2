// Procedural test geometry of any size: a rippled height field of
// 2 x columns x rows triangles (y up, in [-1, 1] x [-1, 1]), for the
// large-mesh test and the benchmarks.
#pragma once
#include <cstddef>
#include "renderer/scene.h"

namespace pl::scenes {

// At least `triangles` triangles (exactly, when it is twice a product columns x rows with
// columns = rows x 2, e.g. 1'000'000 = 2 x 1000 x 500), with per-vertex normals and uvs.
Mesh proceduralHeightField(size_t triangles);

// The height field (diffuse 0.5) under a point light, seen from above: ready to commit.
Scene proceduralMeshScene(size_t triangles);

}  // namespace pl::scenes
