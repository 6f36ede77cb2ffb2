// Sphere lights at the edge of float precision (stress cases
// translated-1e6-furnace and light-near-wall):
//  - a furnace of radius 1e3 centred 1e6 from the origin: its vertices carry
//    float steps of 1/16, so half of them lie "outside" the sphere by more
//    than a fixed relative margin (1e-5); next-event estimation from every
//    one of them must still sample the sphere (it rendered 1% too dark);
//  - MIS needs the density with which illuminate() samples a point; where
//    illuminate() has no sample (a receiver on the shell of an outward
//    sphere), directPdfA() must say 0, not 1 / area.
#include <gtest/gtest.h>
#include "renderer/light.h"
#include "renderer/rng.h"
#include "renderer/sampling.h"

using namespace pl;

TEST(StressSphereLight, FarFromTheOriginEveryVertexOnTheFurnaceSamplesIt) {
    Light l;
    l.type = LightType::Sphere;
    l.center = Vec3(1e6f, 2e5f, -7e5f);
    l.radius = 1e3f;
    l.inward = true;
    l.emission = Rgb(1.f);
    BoundingSphere bounds{l.center, 1.01e3f};
    CounterRng rng(3, 0, 0, Stream::Eye);
    int failed = 0, inconsistent = 0;
    const int n = 4000;
    for (int i = 0; i < n; ++i) {
        // A vertex on the sphere as the renderer computes one: float, centre + r * direction.
        const Vec3 x = l.center + l.radius * sampleUniformSphere(rng.next(), rng.next());
        IlluminationSample s = illuminate(l, bounds, x, rng.next(), rng.next());
        if (!(s.directPdfW > 0.f)) {
            ++failed;
            continue;
        }
        // The area density MIS uses for the sampled point: uniform by area from inside.
        const float pA = directPdfA(l, s.position, x);
        if (std::abs(pA * 4.f * kPi * l.radius * l.radius - 1.f) > 1e-4f) ++inconsistent;
    }
    EXPECT_EQ(failed, 0) << "of " << n << " vertices on the furnace got no light sample";
    EXPECT_EQ(inconsistent, 0);
}

TEST(StressSphereLight, NoSampleMeansZeroDensity) {
    Light l;
    l.type = LightType::Sphere;
    l.center = Vec3(0.2f, -0.1f, 1.0f);
    l.radius = 1.f;
    l.emission = Rgb(1.f);
    BoundingSphere bounds{l.center, 4.f};
    CounterRng rng(5, 0, 0, Stream::Eye);
    int checked = 0;
    for (int i = 0; i < 2000; ++i) {
        const Vec3 dir = sampleUniformSphere(rng.next(), rng.next());
        // On the shell (1e-7 out: inside the numerical margin) and clearly outside (1e-2 out).
        for (float gap : {1e-7f, 1e-2f}) {
            const Vec3 x = l.center + dir * (l.radius * (1.f + gap));
            IlluminationSample s = illuminate(l, bounds, x, rng.next(), rng.next());
            const Vec3 y = l.center + sampleUniformSphere(rng.next(), rng.next()) * l.radius;  // any point on the light
            const float pA = directPdfA(l, s.directPdfW > 0.f ? s.position : y, x);
            if (s.directPdfW > 0.f) {
                EXPECT_GT(pA, 0.f) << "gap " << gap;
            } else {
                EXPECT_EQ(pA, 0.f) << "illuminate() has no sample from " << gap << " outside, directPdfA must be 0";
                ++checked;
            }
        }
    }
    EXPECT_GT(checked, 1000);  // every shell receiver
}
