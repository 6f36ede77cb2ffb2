// The two-dimensional Sobol sequence, Owen-scrambled with hashes (Burley
// 2020, "Practical Hash-based Owen Scrambling", JCGT 9(4)): what the Sobol
// sampler (sampler.h) computes for one 1D or 2D request, from the sample
// index and the request's seed.
#pragma once
#include <cstdint>
#include "vecmath.h"

namespace pl {

namespace sobol {

constexpr uint32_t reverseBits(uint32_t x) {
    x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
    x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
    x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
    x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
    return (x >> 16) | (x << 16);
}

// A hash that only lets higher bits depend on lower ones (Laine and Karras
// 2011; constants of Burley 2020, listing 2).
inline uint32_t laineKarras(uint32_t x, uint32_t seed) {
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return x;
}

// Owen scrambling of a base-2 fraction: a random permutation of every
// aligned interval of every size, nested (Burley 2020, listing 3).
inline uint32_t nestedUniformScramble(uint32_t x, uint32_t seed) {
    return reverseBits(laineKarras(reverseBits(x), seed));
}

// Dimension 1 of the Sobol sequence (primitive polynomial x + 1): the
// direction numbers are v_0 = 1/2, v_i = v_{i-1} xor v_{i-1} / 2.
constexpr uint32_t sobolDimension1(uint32_t index) {
    uint32_t x = 0, v = 0x80000000u;
    for (; index; index >>= 1, v ^= v >> 1)
        if (index & 1u) x ^= v;
    return x;
}

// Dimension 0 is the van der Corput sequence.
inline uint32_t sobolDimension0(uint32_t index) { return reverseBits(index); }

// Dimension 1 is linear over GF(2) in the bits of the index (a digital
// sequence: its point is the generator matrix times the index bits): the XOR of one
// table entry per byte of it. The tables hold the result bit-reversed, the
// form the scramble starts from (the sampler's indices are scrambled, so all
// 32 bits are in use and the loop above would run 32 times).
struct Dimension1Tables {
    uint32_t byte[4][256];
};
constexpr Dimension1Tables makeDimension1Tables() {
    Dimension1Tables t{};
    for (int b = 0; b < 4; ++b)
        for (uint32_t i = 0; i < 256; ++i) t.byte[b][i] = reverseBits(sobolDimension1(i << (8 * b)));
    return t;
}
inline constexpr Dimension1Tables kDimension1Reversed = makeDimension1Tables();
inline uint32_t sobolDimension1Reversed(uint32_t index) {
    const auto& t = kDimension1Reversed.byte;
    return t[0][index & 255u] ^ t[1][(index >> 8) & 255u] ^ t[2][(index >> 16) & 255u] ^ t[3][index >> 24];
}

inline float toUnit(uint32_t x) { return float(x >> 8) * 0x1.0p-24f; }

// A request's seed for each coordinate (the mixing of boost::hash_combine).
inline uint32_t hashCombine(uint32_t seed, uint32_t v) { return seed ^ (v + 0x9e3779b9u + (seed << 6) + (seed >> 2)); }

// One request's point by the definitions: the sample index shuffled by an Owen
// scramble, the Sobol point of the shuffled index, each coordinate scrambled
// with its own seed (Burley 2020, sec. 4). The sampler runs the functions
// below; tests/test_sampler.cpp holds them against these, bit for bit.
inline float pointByDefinition(uint32_t index, uint32_t seed) {
    const uint32_t i = nestedUniformScramble(index, seed);
    return toUnit(nestedUniformScramble(sobolDimension0(i), hashCombine(seed, 1)));
}
inline Vec2 pairByDefinition(uint32_t index, uint32_t seed) {
    const uint32_t i = nestedUniformScramble(index, seed);
    return {toUnit(nestedUniformScramble(sobolDimension0(i), hashCombine(seed, 1))),
            toUnit(nestedUniformScramble(sobolDimension1(i), hashCombine(seed, 2)))};
}

// The same bits written out in the bit-reversed domain, where each scramble is
// one hash: nestedUniformScramble(x, s) = reverseBits(laineKarras(reverseBits(x), s)),
// so the shuffled index is reverseBits(laineKarras(reverseBits(index), s)) and the
// scrambled dimension 0 of i is reverseBits(laineKarras(i, s)).
inline uint32_t shuffledIndex(uint32_t indexReversed, uint32_t seed) {
    return reverseBits(laineKarras(indexReversed, seed));
}
inline float scrambled1D(uint32_t indexReversed, uint32_t seed) {
    const uint32_t i = shuffledIndex(indexReversed, seed);
    return toUnit(reverseBits(laineKarras(i, hashCombine(seed, 1))));
}
inline Vec2 scrambled2D(uint32_t indexReversed, uint32_t seed) {
    const uint32_t i = shuffledIndex(indexReversed, seed);
    return {toUnit(reverseBits(laineKarras(i, hashCombine(seed, 1)))),
            toUnit(reverseBits(laineKarras(sobolDimension1Reversed(i), hashCombine(seed, 2))))};
}

}  // namespace sobol

}  // namespace pl
