// A reference image on disk, for error measurements (convergence.h):
//   REF.exr        the image (lengths 1 .. K),
//   REF_k<k>.exr   optionally its part of each path length k,
//   REF.json       how it was made: scene, settings, samples, time, and the
//                  estimate of its own remaining noise (error_metrics.h).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include "convergence.h"

namespace pl {

std::string referenceSidecarPath(const std::string& exrPath);         // REF.json
std::string referenceLengthPath(const std::string& exrPath, int k);   // REF_k<k>.exr

// Writes the images and the sidecar (`info` plus the lengths written, K and
// the noise floor). Throws std::runtime_error("FILE: reason").
void writeReference(const std::string& exrPath, const ReferenceImages& ref, nlohmann::json info);

// Reads REF.exr (.exr or .pfm) and, when REF.json exists, K, the noise floor
// and (withLengths) the per-length images it lists. Throws std::runtime_error.
ReferenceImages readReference(const std::string& exrPath, bool withLengths);

}  // namespace pl
