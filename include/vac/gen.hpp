// SPDX-License-Identifier: MIT
// Synthetic animations of any size, for tests and benchmarks (vac-gen). A generated
// document is valid (zero validator errors) and depends only on its options: the same
// options and seed give the same document, bit for bit, on every platform (the generator
// uses its own PRNG and only correctly rounded arithmetic).
//
// What a document holds (spec/vac-format.md chapter 3):
// - strokes: chains of key open edges at several key times, joined by inbetween vertices and
//   inbetween open edges; some key times key only a vertex of the stroke (local keyframes:
//   animated vertices of several inbetween vertices);
// - faces: key faces bounded by key closed edges, interpolated by inbetween closed edges and
//   inbetween faces whose animated cycles run through the key closed edges of the key times
//   that have no key face;
// - topological events placed in time: an edge growing from a vertex, a vertex splitting, two
//   vertices merging, an edge cut by an appearing vertex, a hole appearing in a face (a
//   Steiner cycle growing into a closed edge), a closed edge shrinking to a point.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "vac/document.hpp"

VAC_API_BEGIN
namespace vac {

enum class GenPreset : std::uint8_t {
    Long,  ///< a long animation: units start one after the other, few cells alive at once
    Huge,  ///< one huge frame: every unit lives over the same key times
};
const char* genPresetName(GenPreset preset);
bool parseGenPreset(std::string_view name, GenPreset& out);

/// Topological events, in the order they are handed out to units.
enum class GenEvent : std::uint8_t { Grow, Split, Merge, Cut, Hole, Shrink };
inline constexpr int kGenEventKinds = 6;
const char* genEventName(GenEvent event);

struct GenOptions {
    std::uint32_t strokes = 64;  ///< animated strokes (a split or merge pair counts two)
    std::uint32_t keys = 4;      ///< key times per stroke and face (1 = a still image)
    std::uint32_t samples = 16;  ///< samples per key curve (at least 2)
    std::uint32_t faces = 16;    ///< animated filled faces
    std::uint32_t events = 12;   ///< topological events, spread over strokes and faces
    std::uint64_t seed = 1;
    GenPreset preset = GenPreset::Long;
};

/// Upper bounds of the options, so that a typo cannot ask for terabytes.
struct GenBounds {
    static constexpr std::uint32_t maxUnits = 20000000;  ///< strokes, faces
    static constexpr std::uint32_t maxKeys = 100000;
    static constexpr std::uint32_t maxSamples = 100000;
};

/// What was generated: events actually placed (events that do not fit, e.g. with one key
/// time or too few strokes, are dropped) and cell counts.
struct GenStats {
    std::uint32_t events[kGenEventKinds] = {};
    std::uint64_t localKeys = 0;  ///< key times keying only part of a stroke or face
    std::uint64_t cells = 0;
    std::uint32_t placedEvents() const;
};

/// Empty string when the options are usable, else why not.
std::string checkGenOptions(const GenOptions& options);

/// Builds the document (one layer). Options must pass checkGenOptions().
Document generateDocument(const GenOptions& options, GenStats* stats = nullptr);

/// Options with strokes and faces scaled (in proportion) so that `measure` of the generated
/// document is about targetBytes; `measure` is typically the size of an encoding.
GenOptions scaleGenOptions(const GenOptions& base, std::uint64_t targetBytes,
                           const std::function<std::uint64_t(const Document&)>& measure);

}  // namespace vac
VAC_API_END
