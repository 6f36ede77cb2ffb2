#include "shadow_batch.h"
#include <embree3/rtcore.h>
#include <cmath>

namespace pl {

struct ShadowBatch::Packet {
    RTCRay8 rays;
    alignas(32) int valid[8];
};

ShadowBatch::ShadowBatch() = default;
ShadowBatch::~ShadowBatch() = default;
ShadowBatch::ShadowBatch(const ShadowBatch&) = default;
ShadowBatch& ShadowBatch::operator=(const ShadowBatch&) = default;

int ShadowBatch::add(const Scene& scene, const Vec3& a, const Vec3& na, const Vec3& b, const Vec3& nb) {
    Vec3 dir;
    float tMin, tMax;
    const Scene::Segment kind = scene.shadowSegment(a, na, b, nb, dir, tMin, tMax);
    int lane = -1;
    bool visible = true;
    if (kind == Scene::Segment::Grazing)
        visible = scene.visible(a, na, b, nb);
    else if (kind == Scene::Segment::Ray && scene.directSphereBlocks(a, dir, tMin, tMax))
        visible = false;  // Scene::occluded tests its direct spheres first, too
    else if (kind == Scene::Segment::Ray)
        lane = rays_++;
    if (lane >= 0) {
        if (size_t(lane / 8) == packets_.size()) packets_.emplace_back();
        Packet& p = packets_[size_t(lane / 8)];
        const int j = lane % 8;
        p.rays.org_x[j] = a.x;
        p.rays.org_y[j] = a.y;
        p.rays.org_z[j] = a.z;
        p.rays.dir_x[j] = dir.x;
        p.rays.dir_y[j] = dir.y;
        p.rays.dir_z[j] = dir.z;
        p.rays.tnear[j] = tMin;
        p.rays.tfar[j] = tMax;
        p.rays.time[j] = 0.f;
        p.rays.mask[j] = ~0u;
        p.rays.id[j] = unsigned(j);
        p.rays.flags[j] = 0u;
        p.valid[j] = -1;
    }
    lane_.push_back(lane);
    answer_.push_back(visible);
    return int(lane_.size() - 1);
}

// A packet costs about as much as three single rays, whatever its lanes hold:
// full packets as they are, the last one with its unused lanes off, or its
// rays one by one (Scene::occluded) when there are fewer than three (or the
// device has no native 8-wide packets).
void ShadowBatch::trace(const Scene& scene) {
    if (rays_ == 0) return;
    const size_t n = size_t(rays_ + 7) / 8;
    const bool packets = scene.rayPackets8();
    for (size_t i = 0; i < n; ++i) {
        Packet& p = packets_[i];
        const int used = i + 1 < n ? 8 : rays_ - int(8 * i);
        if (used < 3 || !packets) {
            for (int j = 0; j < used; ++j)  // its direct spheres, tested again, do not block (add())
                if (scene.occluded(Vec3(p.rays.org_x[j], p.rays.org_y[j], p.rays.org_z[j]),
                                   Vec3(p.rays.dir_x[j], p.rays.dir_y[j], p.rays.dir_z[j]), p.rays.tnear[j],
                                   p.rays.tfar[j]))
                    p.rays.tfar[j] = -INFINITY;
            continue;
        }
        for (int j = used; j < 8; ++j) p.valid[j] = 0;
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        rtcOccluded8(p.valid, scene.embreeScene(), &ctx, &p.rays);
    }
    for (size_t i = 0; i < lane_.size(); ++i)
        if (lane_[i] >= 0) answer_[i] = !(packets_[size_t(lane_[i] / 8)].rays.tfar[lane_[i] % 8] < 0.f);
}

void ShadowBatch::clear() {
    lane_.clear();
    answer_.clear();
    rays_ = 0;
}

}  // namespace pl
