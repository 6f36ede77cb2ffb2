// Where a sample's random numbers come from. Both samplers are pure
// functions of (seed, pixel, sample index, stream, dimension), so any sample
// can be regenerated exactly, whatever the number of threads.
//
// - Independent: the counter-based generator of rng.h, one value per
//   dimension; every estimate of a pixel is independent of the others.
// - Sobol: the first two dimensions of the Sobol sequence, Owen-scrambled
//   with hashes (Burley 2020, "Practical Hash-based Owen Scrambling"), for
//   every 1D or 2D request ("padding"). Each request gets its own per-pixel
//   shuffle of the sample index and its own scrambles, so the samples of one
//   pixel are stratified in every 1D and 2D projection the walk asks for,
//   while different requests and different pixels stay uncorrelated.
//
// A request is a "dimension": next() and next2D() each use one. The layout
// per stream (docs/sampler.md): the eye walk asks for the pixel position
// (2D), the lens (2D), then per bounce the lobe (1D), the direction (2D) and
// Russian roulette (1D); the light walk for the light (1D), the point on it
// (2D), the direction (2D), then per bounce the same as the eye walk; the
// connection stream for s = 1 per t (light 1D, point 2D) and t = 1 per s
// (lens 2D).
#pragma once
#include <cstdint>
#include "rng.h"
#include "sobol.h"
#include "vecmath.h"

namespace pl {

enum class SamplerKind { Independent, Sobol };
const char* samplerName(SamplerKind k);

class Sampler {
public:
    Sampler(SamplerKind kind, uint64_t seed, uint64_t pixel, uint64_t sampleIndex, Stream stream)
        : counter_(seed, pixel, sampleIndex, stream),
          // The scrambling key: only the Sobol sampler uses it (no set-up cost for the independent one).
          key_(kind == SamplerKind::Sobol
                   ? mix64(mix64(seed ^ 0x5851f42d4c957f2dULL) ^ pixel) ^ (uint64_t(stream) * 0xD6E8FEB86659FD93ULL)
                   : 0),
          indexReversed_(kind == SamplerKind::Sobol ? sobol::reverseBits(uint32_t(sampleIndex)) : 0),
          sobol_(kind == SamplerKind::Sobol) {}

    // A uniform float in [0, 1): one dimension.
    // (The independent path is small enough to inline; the Sobol one is not.)
    float next() { return sobol_ ? sobolNext() : counter_.next(); }

    // A uniform point in [0, 1)^2: one dimension too, stratified as a pair.
    Vec2 next2D() {
        if (sobol_) return sobolNext2D();
        const float u = counter_.next();
        return {u, counter_.next()};
    }

    // How many requests were made so far.
    uint32_t dimension() const { return sobol_ ? dimension_ : counter_.dimension(); }

private:
    [[gnu::noinline]] float sobolNext() { return sobol::scrambled1D(indexReversed_, nextSeed()); }
    [[gnu::noinline]] Vec2 sobolNext2D() { return sobol::scrambled2D(indexReversed_, nextSeed()); }
    uint32_t nextSeed() { return uint32_t(mix64(key_ + 0x9e3779b97f4a7c15ULL * (++dimension_))); }

    CounterRng counter_;
    uint64_t key_;
    uint32_t indexReversed_;  // the sample index, bit-reversed (Sobol)
    uint32_t dimension_ = 0;
    bool sobol_;
};

}  // namespace pl
