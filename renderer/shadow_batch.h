// The shadow rays of one sample, traced together. A technique that needs a
// visibility test queues its segment and learns the answer after trace().
// A segment that one occlusion ray decides (Scene::shadowSegment) goes into a
// packet of eight for Embree (rtcOccluded8), which on a small scene costs
// about a third of eight single rays; the others (too short, grazing ends, a
// direct sphere in the way) are answered when queued, as Scene::visible
// answers them. Every answer is the one Scene::visible gives.
#pragma once
#include <embree3/rtcore.h>
#include <vector>
#include "scene.h"

namespace pl {

class ShadowBatch {
public:
    // Queues the segment a - b (normals as in Scene::visible); returns its index.
    int add(const Scene& scene, const Vec3& a, const Vec3& na, const Vec3& b, const Vec3& nb);
    // Answers every queued segment.
    void trace(const Scene& scene);
    bool visible(int i) const { return answer_[size_t(i)] != 0; }
    void clear();
    int rays() const { return rays_; }  // queued for Embree

private:
    struct Packet {
        RTCRay8 rays;
        alignas(32) int valid[8];
    };
    std::vector<Packet> packets_;        // the queued occlusion rays, eight to a packet
    std::vector<int> lane_;              // per segment: its ray's index in the packets, or -1 (answered)
    std::vector<unsigned char> answer_;  // per segment: visible
    int rays_ = 0;                       // occlusion rays in the packets
};

}  // namespace pl
