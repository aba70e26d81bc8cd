// SPDX-License-Identifier: MIT
// The checks a writer runs before it writes a byte (spec 7.11): what the encoding cannot hold
// so that its reader reads back an equal document. One pass over the document; every
// problem is recorded in the WriteResult with the layer, the cell and the value.
#pragma once

#include <cstddef>
#include <string>

#include "vac/document.hpp"
#include "vac/write.hpp"

namespace vac::detail {

struct WriteRules {
    /// The encoding lists cells in depth order (XML, the slice formats): the order must name
    /// every cell exactly once. Otherwise (binary) any order is held as it is.
    bool orderIsPermutation = true;
    /// A slice format: key cells only.
    bool keyCellsOnly = false;
    /// Strings (names, meta, kept attributes) must be UTF-8 that XML can carry.
    bool strings = true;
    /// The encoding writes the document's and layers' own values (meta, playback, canvas,
    /// background, extensions), not only the cells.
    bool documentValues = true;
    /// The ranges the readers hold (XML and binary readers keep nothing outside them): colour
    /// channels (3.9), a positive fps, a canvas size not negative, a background opacity in [0, 1].
    bool readerRanges = true;
    /// Every curve sample finite. false: the writer checks them itself as it encodes them,
    /// and runs the checks again with this set when it finds one that is not (binary: a
    /// pass over every sample fewer).
    bool curves = true;
};

/// Appends to `out` every problem of `doc` under `rules`: numbers that are not finite, ids
/// beyond kMaxId, depth orders, cell kinds, strings. Returns out.ok().
bool checkWritable(const Document& doc, const WriteRules& rules, WriteResult& out);

/// "layer 0 key-vertex 3" style prefix of writer messages.
std::string writeSubject(const Layer& layer, int layerIndex, CellRef cell);

/// Keeps a writer's output as it was unless the writer finishes: when an exception
/// (std::bad_alloc) leaves the writer, the bytes it appended are cut off again (vac/vac.hpp:
/// a failed allocation never leaves part of a document). Cutting off does not allocate.
class AppendGuard {
public:
    explicit AppendGuard(std::string& out) noexcept : out_(out), size_(out.size()) {}
    ~AppendGuard() {
        if (!done_) out_.resize(size_);
    }
    AppendGuard(const AppendGuard&) = delete;
    AppendGuard& operator=(const AppendGuard&) = delete;
    void done() noexcept { done_ = true; }  ///< The writer finished: keep what it appended.

private:
    std::string& out_;
    std::size_t size_;
    bool done_ = false;
};

}  // namespace vac::detail
