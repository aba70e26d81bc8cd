// SPDX-License-Identifier: MIT
// Internals of the generator (include/vac/gen.hpp): the PRNG, shapes, and the two kinds of
// units (strokes, faces) that generate.cpp places in time.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "vac/builder.hpp"
#include "vac/gen.hpp"

namespace vac::gen {

/// splitmix64: tiny, fast, and the same sequence everywhere (std:: distributions are not).
class Rng {
public:
    explicit Rng(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    /// Uniform in [0, 1), 53 random bits.
    double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    double range(double lo, double hi) { return lo + (hi - lo) * unit(); }
    /// Uniform integer in [0, n), n > 0.
    std::uint32_t below(std::uint32_t n) { return static_cast<std::uint32_t>((next() >> 32) * n >> 32); }
    bool chance(double p) { return unit() < p; }

private:
    std::uint64_t state_;
};

/// An independent stream per unit, so that unit i does not depend on how many units precede it.
inline Rng unitRng(std::uint64_t seed, std::uint64_t salt, std::uint64_t index) {
    Rng mix(seed ^ (salt * 0xD1B54A32D192ED03ull));
    std::uint64_t a = mix.next();
    return Rng(a ^ (index * 0x9E3779B97F4A7C15ull) ^ (index << 17));
}

/// Three decimals, like coordinates in real files; never a negative zero. Exact: floor and
/// division by 1000 are correctly rounded, so every platform gets the same bits.
inline double round3(double v) { return std::floor(v * 1000.0 + 0.5) / 1000.0 + 0.0; }

inline constexpr double kCanvasWidth = 1920.0;
inline constexpr double kCanvasHeight = 1080.0;
inline constexpr Id kNoId = 0xFFFFFFFFu;

/// A unit's key times (increasing) and the event it carries, if any.
struct UnitPlan {
    std::vector<double> times;
    bool hasEvent = false;
    GenEvent event = GenEvent::Grow;
};

/// Adds one stroke (or, for Split and Merge, a pair of strokes meeting at a vertex).
void addStroke(LayerBuilder& builder, Rng& rng, const UnitPlan& plan, std::uint32_t samples, GenStats& stats);
/// Adds one face (with a hole for the Hole event, shrinking to a point for Shrink).
void addFace(LayerBuilder& builder, Rng& rng, const UnitPlan& plan, std::uint32_t samples, GenStats& stats);

/// Which of the key times are full keys (every part keyed) rather than local keyframes.
/// `mustBeFull[k]` forces key k; the first and last keys are always full.
std::vector<bool> chooseFullKeys(Rng& rng, std::size_t keys, const std::vector<bool>& mustBeFull);

/// A random colour with integer channels, opaque or half transparent.
Color randomColor(Rng& rng, double minChannel, bool allowTranslucent);

}  // namespace vac::gen
