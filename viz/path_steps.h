// The step-by-step reveal of one sample, in the order the renderer sampled
// it (bpt.cpp): the light subpath (emission y0, each scattering y1.., and the
// t = 0 lens hits met on the way), the eye subpath (z0 on the lens, each
// scattering z1.., and the s = 0 light hits), the connections per eye vertex
// (s = 1, then s >= 2), the t = 1 splats, under PPM, BPM and VCM the merges
// (in the render's order), and the final combination. Every number in the
// texts is copied from the PathRecord.
#pragma once
#include <string>
#include <vector>
#include "renderer/path_record.h"

namespace pl::viz {

enum class StepKind { LightVertex, EyeVertex, Technique, Merge, Combination };

struct PathStep {
    StepKind kind;
    int index = 0;       // vertex index (y_i / z_i), or index into PathRecord::techniques or ::merges
    std::string title;   // "emission: y0 on a light"
    std::string detail;  // the renderer's numbers
};

std::vector<PathStep> pathSteps(const PathRecord& rec);

// What is visible after step `upTo` (inclusive; < 0 or past the end: everything).
struct PathReveal {
    std::vector<bool> light, eye, technique, merge;
    bool combination = false;
    int current = -1;                        // the step just revealed
    int currentTechnique = -1;               // its technique (index into PathRecord::techniques), or -1
    int currentMerge = -1;                   // its merge (index into PathRecord::merges), or -1
    int currentLight = -1, currentEye = -1;  // its vertex, or -1
};
PathReveal revealSteps(const PathRecord& rec, const std::vector<PathStep>& steps, int upTo);

// Numbers as the inspector prints them (6 significant digits).
std::string formatNumber(double v);
std::string formatRgb(const Rgb& c);
std::string formatVec(const Vec3& v);

}  // namespace pl::viz
