// SPDX-License-Identifier: MIT
#include "xml/layer_bodies.hpp"

#include <algorithm>
#include <cstring>

namespace vac::xml {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// The end (one past) of `what` found from `from`, or `size` when absent (not in checked input).
std::size_t after(const char* data, std::size_t size, std::size_t from, const char* what) {
    const std::size_t n = std::strlen(what);
    for (std::size_t i = from; i + n <= size; ++i) {
        const void* q = std::memchr(data + i, what[0], size - i);
        if (!q) break;
        i = static_cast<std::size_t>(static_cast<const char*>(q) - data);
        if (i + n <= size && std::memcmp(data + i, what, n) == 0) return i + n;
    }
    return size;
}

// The '>' that ends the start tag at `from` (quoted attribute values may hold '>').
std::size_t tagEnd(const char* data, std::size_t size, std::size_t from) {
    std::size_t i = from;
    while (i < size && data[i] != '>') {
        if (data[i] == '"' || data[i] == '\'') {
            const void* q = std::memchr(data + i + 1, data[i], size - i - 1);
            if (!q) return size;
            i = static_cast<std::size_t>(static_cast<const char*>(q) - data);
        }
        ++i;
    }
    return i;
}

}  // namespace

bool findLayerBodies(const char* data, std::size_t size, std::size_t pieceBytes, std::size_t maxCells,
                     bool (*isCell)(const char* name, CellType& type), std::vector<LayerBody>& out) {
    out.clear();
    std::size_t depth = 0;      // elements open
    LayerBody* body = nullptr;  // the layer whose content is being scanned (depth 2)
    std::size_t pieceStart = 0, lastEnd = 0;
    std::size_t p = 0;
    while (p < size) {
        const void* lt = std::memchr(data + p, '<', size - p);
        if (!lt) break;
        const std::size_t i = static_cast<std::size_t>(static_cast<const char*>(lt) - data);
        std::size_t end;  // one past the item that starts at i
        if (i + 1 < size && data[i + 1] == '/') {
            end = tagEnd(data, size, i) + 1;
            if (body && depth == 2) {  // </layer>
                body->end = i;
                for (std::size_t k = lastEnd; k < i; ++k)
                    if (!isSpace(data[k])) return false;
                if (body->begin < i) {
                    if (static_cast<unsigned char>(data[body->begin]) == 0xEF) return false;
                    if (body->cuts.empty() || body->cuts.back() != i) body->cuts.push_back(i);
                }
                body = nullptr;
            }
            --depth;
        } else if (i + 3 < size && std::memcmp(data + i, "<!--", 4) == 0) {
            end = after(data, size, i + 4, "-->");
        } else if (i + 8 < size && std::memcmp(data + i, "<![CDATA[", 9) == 0) {
            end = after(data, size, i + 9, "]]>");
        } else if (i + 1 < size && data[i + 1] == '?') {
            end = after(data, size, i + 2, "?>");
        } else if (i + 1 < size && data[i + 1] == '!') {
            end = tagEnd(data, size, i) + 1;
        } else {
            const std::size_t gt = tagEnd(data, size, i);
            end = gt + 1;
            const bool empty = gt < size && data[gt - 1] == '/';
            std::size_t nameEnd = i + 1;
            while (nameEnd < gt && !isSpace(data[nameEnd]) && data[nameEnd] != '/') ++nameEnd;
            const std::size_t nameLen = nameEnd - i - 1;
            if (depth == 1 && nameLen == 5 && std::memcmp(data + i + 1, "layer", 5) == 0) {
                out.emplace_back();
                out.back().begin = out.back().end = end;
                if (!empty) {
                    body = &out.back();
                    pieceStart = lastEnd = end;
                }
            } else if (body && depth == 2 && body->cellElements < maxCells) {
                char name[32];
                CellType type;
                if (nameLen < sizeof name) {
                    std::memcpy(name, data + i + 1, nameLen);
                    name[nameLen] = 0;
                    if (isCell(name, type)) {
                        ++body->cellElements;
                        ++body->cells[kindOf(type)];
                    }
                }
            }
            if (!empty) ++depth;
        }
        p = end > i ? end : i + 1;
        if (body && depth == 2) {  // an item of the layer's content ended at `end`
            lastEnd = end;
            if (end - pieceStart >= pieceBytes && end < size && static_cast<unsigned char>(data[end]) != 0xEF) {
                body->cuts.push_back(end);
                pieceStart = end;
            }
        }
    }
    return true;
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
