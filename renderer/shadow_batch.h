// Shadow rays traced together: a technique that needs a visibility test
// queues its segment and learns the answer after trace(). A segment that one
// occlusion ray decides (Scene::shadowSegment) goes into a packet of sixteen
// for Embree: rtcOccluded16 on its AVX-512 kernels, else two rtcOccluded8
// (Scene::occlusionPacketWidth). On a small scene either packet costs about
// as much as three single rays, so fewer than three rays go one by one. The
// other segments (too short, a grazing end, a direct sphere in the way) are
// answered when queued, as Scene::visible answers them. The packet and
// single-ray queries answer alike in every test (tests/test_shadow_batch).
#pragma once
#include <vector>
#include "scene.h"

namespace pl {

class ShadowBatch {
public:
    ShadowBatch();
    ~ShadowBatch();
    ShadowBatch(const ShadowBatch&);
    ShadowBatch& operator=(const ShadowBatch&);
    // Queues the segment a - b (normals as in Scene::visible); returns its index.
    int add(const Scene& scene, const Vec3& a, const Vec3& na, const Vec3& b, const Vec3& nb);
    // Answers every queued segment, in packets as wide as the scene's device
    // traces natively (Scene::occlusionPacketWidth), or `width` (16, 8 or 1)
    // if that is narrower.
    void trace(const Scene& scene) { trace(scene, scene.occlusionPacketWidth()); }
    void trace(const Scene& scene, int width);
    bool visible(int i) const { return answer_[size_t(i)] != 0; }
    // Whether segment i went to Embree (else it was answered when queued).
    bool traced(int i) const { return lane_[size_t(i)] >= 0; }
    void clear();
    int rays() const { return rays_; }  // queued for Embree
    bool empty() const { return lane_.empty(); }

private:
    struct Packet;                       // Embree's RTCRay16 and its lane mask (shadow_batch.cpp)
    std::vector<Packet> packets_;        // the queued occlusion rays, sixteen to a packet
    std::vector<int> lane_;              // per segment: its ray's index in the packets, or -1 (answered)
    std::vector<unsigned char> answer_;  // per segment: visible
    int rays_ = 0;                       // occlusion rays in the packets
};

}  // namespace pl
