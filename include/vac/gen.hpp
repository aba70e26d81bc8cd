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
#include <optional>
#include <string>
#include <string_view>

#include "vac/document.hpp"

VAC_API_BEGIN
namespace vac {

enum class GenPreset : std::uint8_t {
    Long,  ///< a long animation: units start one after the other, few cells alive at once
    Huge,  ///< one huge frame: every unit lives over the same key times
};
/// "long" or "huge".
const char* genPresetName(GenPreset preset) noexcept;
/// The preset named `name` (genPresetName()), or nothing.
std::optional<GenPreset> parseGenPreset(std::string_view name) noexcept;

/// Topological events, in the order they are handed out to units.
enum class GenEvent : std::uint8_t { Grow, Split, Merge, Cut, Hole, Shrink };
inline constexpr int kGenEventKinds = 6;
/// "grow", "split", "merge", "cut", "hole" or "shrink".
const char* genEventName(GenEvent event) noexcept;

/// What to generate (bounded by GenBounds; checkGenOptions() says what is wrong).
struct GenOptions {
    std::uint32_t strokes = 64;          ///< animated strokes (a split or merge pair counts two)
    std::uint32_t keys = 4;              ///< key times per stroke and face (1 = a still image)
    std::uint32_t samples = 16;          ///< samples per key curve (at least 2)
    std::uint32_t faces = 16;            ///< animated filled faces
    std::uint32_t events = 12;           ///< topological events, spread over strokes and faces
    std::uint64_t seed = 1;              ///< seed of the generator's own PRNG
    GenPreset preset = GenPreset::Long;  ///< how units are placed in time
};

/// Upper bounds of the options, so that a typo cannot ask for terabytes.
struct GenBounds {
    static constexpr std::uint32_t maxUnits = 20000000;  ///< strokes, faces
    static constexpr std::uint32_t maxKeys = 100000;     ///< key times
    static constexpr std::uint32_t maxSamples = 100000;  ///< samples per curve
};

/// What was generated: events actually placed (events that do not fit, e.g. with one key
/// time or too few strokes, are dropped) and cell counts.
struct GenStats {
    std::uint32_t events[kGenEventKinds] = {};    ///< events placed, indexed by GenEvent
    std::uint64_t localKeys = 0;                  ///< key times keying only part of a stroke or face
    std::uint64_t cells = 0;                      ///< cells of the document
    std::uint32_t placedEvents() const noexcept;  ///< Sum of `events`.
};

/// Empty string when the options are usable, else why not.
std::string checkGenOptions(const GenOptions& options);

/// A generated document, or why none was (options checkGenOptions() refuses). A plain value.
struct [[nodiscard]] GenResult {
    Document document;                                        ///< one layer; empty when !ok()
    GenStats stats;                                           ///< what was generated
    std::string error;                                        ///< checkGenOptions()'s message; empty when ok()
    bool ok() const noexcept { return error.empty(); }        ///< No error.
    explicit operator bool() const noexcept { return ok(); }  ///< ok()
};

/// Builds the document (one layer), or refuses options checkGenOptions() refuses.
/// Thread-safe: it shares no state.
GenResult generateDocument(const GenOptions& options);

/// Options with strokes and faces scaled (in proportion) so that `measure` of the generated
/// document is about targetBytes; `measure` is typically the size of an encoding.
GenOptions scaleGenOptions(const GenOptions& base, std::uint64_t targetBytes,
                           const std::function<std::uint64_t(const Document&)>& measure);

}  // namespace vac
VAC_API_END
