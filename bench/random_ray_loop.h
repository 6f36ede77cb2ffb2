// A second bare Embree loop: incoherent random rays on the render's own Embree
// scene (robust mode, plus the few analytic spheres the scene tests itself,
// Scene::directSpheres), with the random numbers generated in the loop.
// Closest-hit rays start at uniformly random points on the scene's surfaces
// (by area: triangles and spheres) in uniformly random directions; occlusion
// rays are segments between two such points (both ends shortened by
// rayEpsilon). The same counts of both kinds as a render, oneTBB in parallel.
#pragma once
#include <cstdint>
#include "bare_ray_loop.h"
#include "renderer/scene.h"

namespace pl::bench {

// threads = 0: all cores. Throws std::invalid_argument for a scene without surface area.
BareLoopResult traceRandomLoop(const Scene& scene, uint64_t closest, uint64_t shadow, int threads, uint64_t seed);

}  // namespace pl::bench
