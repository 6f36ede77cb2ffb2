#include "shadow_batch.h"
#include <embree3/rtcore.h>
#include <algorithm>
#include <cmath>

namespace pl {

// The lanes' fields that every shadow ray shares are set once, when the packet is made.
struct ShadowBatch::Packet {
    RTCRay16 rays;
    alignas(64) int valid[16];
    Packet() {
        for (int j = 0; j < 16; ++j) {
            rays.time[j] = 0.f;
            rays.mask[j] = ~0u;
            rays.id[j] = unsigned(j);
            rays.flags[j] = 0u;
        }
    }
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
        if (size_t(lane / 16) == packets_.size()) packets_.emplace_back();
        Packet& p = packets_[size_t(lane / 16)];
        const int j = lane % 16;
        p.rays.org_x[j] = a.x;
        p.rays.org_y[j] = a.y;
        p.rays.org_z[j] = a.z;
        p.rays.dir_x[j] = dir.x;
        p.rays.dir_y[j] = dir.y;
        p.rays.dir_z[j] = dir.z;
        p.rays.tnear[j] = tMin;
        p.rays.tfar[j] = tMax;
        p.valid[j] = -1;
    }
    lane_.push_back(lane);
    answer_.push_back(visible);
    return int(lane_.size() - 1);
}

namespace {

// Rays [from, from + used) of a 16-lane packet, one by one (its direct spheres,
// tested again by Scene::occluded, do not block: add() tested them).
void traceSingles(const Scene& scene, RTCRay16& r, int from, int used) {
    for (int j = from; j < from + used; ++j)
        if (scene.occluded(Vec3(r.org_x[j], r.org_y[j], r.org_z[j]), Vec3(r.dir_x[j], r.dir_y[j], r.dir_z[j]),
                           r.tnear[j], r.tfar[j]))
            r.tfar[j] = -INFINITY;
}

// Lanes [from, from + 8) of a 16-lane packet as an 8-wide packet.
void traceHalf(const Scene& scene, RTCRay16& r, const int* valid16, int from) {
    alignas(32) RTCRay8 h;
    alignas(32) int valid[8];
    for (int j = 0; j < 8; ++j) {
        const int k = from + j;
        h.org_x[j] = r.org_x[k], h.org_y[j] = r.org_y[k], h.org_z[j] = r.org_z[k];
        h.dir_x[j] = r.dir_x[k], h.dir_y[j] = r.dir_y[k], h.dir_z[j] = r.dir_z[k];
        h.tnear[j] = r.tnear[k], h.tfar[j] = r.tfar[k], h.time[j] = r.time[k];
        h.mask[j] = r.mask[k], h.id[j] = r.id[k], h.flags[j] = r.flags[k];
        valid[j] = valid16[k];
    }
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    rtcOccluded8(valid, scene.embreeScene(), &ctx, &h);
    for (int j = 0; j < 8; ++j) r.tfar[from + j] = h.tfar[j];
}

}  // namespace

// A packet costs about as much as three single rays, whatever its lanes hold
// (16-wide on Embree's AVX-512 kernels as 8-wide on its AVX2 ones): full
// packets as they are, the last one with its unused lanes off, or its rays one
// by one (Scene::occluded) when there are fewer than three (per half, when the
// packets go as two of eight; all of them with width 1).
void ShadowBatch::trace(const Scene& scene, int width) {
    if (rays_ == 0) return;
    width = std::min(width, scene.occlusionPacketWidth());  // emulated 16-wide queries assert on lanes switched off
    const int n = (rays_ + 15) / 16;
    for (int i = 0; i < n; ++i) {
        Packet& p = packets_[size_t(i)];
        const int used = i + 1 < n ? 16 : rays_ - 16 * i;
        for (int j = used; j < 16; ++j) p.valid[j] = 0;
        if (width == 16 && used >= 3) {
            RTCIntersectContext ctx;
            rtcInitIntersectContext(&ctx);
            rtcOccluded16(p.valid, scene.occlusionScene(), &ctx, &p.rays);
            continue;
        }
        for (int h = 0; h < 16 && h < used; h += 8) {
            const int inHalf = std::min(8, used - h);
            if (width >= 8 && inHalf >= 3)
                traceHalf(scene, p.rays, p.valid, h);
            else
                traceSingles(scene, p.rays, h, inHalf);
        }
    }
    for (size_t i = 0; i < lane_.size(); ++i)
        if (lane_[i] >= 0) answer_[i] = !(packets_[size_t(lane_[i] / 16)].rays.tfar[lane_[i] % 16] < 0.f);
}

void ShadowBatch::clear() {
    lane_.clear();
    answer_.clear();
    rays_ = 0;
}

}  // namespace pl
