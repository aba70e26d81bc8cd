// SPDX-License-Identifier: MIT
#include "xml/layer_bodies.hpp"

#include <algorithm>
#include <cstring>

namespace vac::xml {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

}  // namespace

LayerBodyFinder::LayerBodyFinder(const char* data, std::size_t size, std::size_t pieceBytes, std::size_t maxCells,
                                 bool (*isCell)(std::string_view, CellType&), std::vector<LayerBody>& out)
    : data_(data),
      size_(size),
      pieceBytes_(std::max<std::size_t>(pieceBytes, 1)),
      maxCells_(maxCells),
      isCell_(isCell),
      out_(out) {
    out_.clear();
}

void LayerBodyFinder::startTag(std::size_t depth, const char* name, std::size_t nameLength, std::size_t end,
                               bool empty) {
    if (!exact_) return;
    if (depth == 1) {
        if (nameLength == 5 && std::memcmp(name, "layer", 5) == 0) {
            out_.emplace_back();
            out_.back().begin = out_.back().end = end;
            if (!empty) {
                inBody_ = true;
                pieceStart_ = lastEnd_ = end;
            }
        }
        return;
    }
    if (!inBody_ || depth != 2) return;
    LayerBody& body = out_.back();
    if (body.cellElements < maxCells_) {
        CellType type;
        const bool cell = isCell_(std::string_view(name, nameLength), type);
        body.types.push_back(cell ? static_cast<std::uint8_t>(type) : kNotACell);
        if (cell) {
            ++body.cellElements;
            ++body.cells[kindOf(type)];
        }
    }
    if (empty) itemEnded(end);
}

void LayerBodyFinder::endTag(std::size_t depth, std::size_t begin, std::size_t end) {
    if (!exact_ || !inBody_) return;
    if (depth == 2) {
        itemEnded(end);
        return;
    }
    // </layer> (depth 1): pugixml would read text after the last child differently in a piece.
    LayerBody& body = out_.back();
    inBody_ = false;
    body.end = begin;
    for (std::size_t k = lastEnd_; k < begin; ++k)
        if (!isSpace(data_[k])) exact_ = false;
    if (body.begin < begin) {
        if (static_cast<unsigned char>(data_[body.begin]) == 0xEF) exact_ = false;
        if (body.cuts.empty() || body.cuts.back() != begin) body.cuts.push_back(begin);
    }
}

void LayerBodyFinder::otherMarkup(std::size_t depth, std::size_t end) {
    if (exact_ && inBody_ && depth == 2) itemEnded(end);
}

// An item of the layer's content ended at `end`: the piece may end there, unless a U+FEFF
// (which pugixml would skip as a byte-order mark at the start of a piece) follows.
void LayerBodyFinder::itemEnded(std::size_t end) {
    lastEnd_ = end;
    if (end - pieceStart_ >= pieceBytes_ && end < size_ && static_cast<unsigned char>(data_[end]) != 0xEF) {
        out_.back().cuts.push_back(end);
        pieceStart_ = end;
    }
}

bool findLayerBodies(const char* data, std::size_t size, std::size_t pieceBytes, std::size_t maxCells,
                     bool (*isCell)(std::string_view name, CellType& type), std::vector<LayerBody>& out) {
    LayerBodyFinder finder(data, size, pieceBytes, maxCells, isCell, out);
    WellFormedError err;
    return checkWellFormed(data, size, err, kVacNames, &finder) && finder.exact();
}

void Skeleton::build(const char* data, std::size_t size) {
    bytes.clear();
    runs.clear();
    std::size_t from = 0;
    auto copy = [&](std::size_t to) {
        runs.emplace_back(bytes.size(), from);
        bytes.insert(bytes.end(), data + from, data + to);
    };
    for (const LayerBody& b : bodies) {
        if (b.begin == b.end) continue;
        copy(b.begin);
        from = b.end;
    }
    copy(size);
}

std::uint64_t Skeleton::offsetOf(const char* p) const {
    if (bytes.empty() || p < bytes.data() || p > bytes.data() + bytes.size()) return kNoOffset;
    const std::size_t at = static_cast<std::size_t>(p - bytes.data());
    auto run =
        std::upper_bound(runs.begin(), runs.end(), at,
                         [](std::size_t v, const std::pair<std::size_t, std::size_t>& r) { return v < r.first; });
    --run;  // runs[0] starts at 0
    return static_cast<std::uint64_t>(run->second + (at - run->first));
}

}  // namespace vac::xml
