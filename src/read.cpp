// SPDX-License-Identifier: MIT
// Shared reader support: line index, source map, reading a file into memory.
#include "vac/read.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "util/platform.hpp"

namespace vac {

LineIndex::LineIndex(const char* data, std::size_t size) {
    starts_.push_back(0);
    const char* p = data;
    const char* end = data + size;
    while (p < end) {
        const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
        if (!nl) break;
        p = static_cast<const char*>(nl) + 1;
        starts_.push_back(static_cast<std::uint64_t>(p - data));
    }
}

void LineIndex::locate(std::uint64_t offset, std::uint32_t& line, std::uint32_t& column) const {
    if (starts_.empty() || offset == kNoOffset) {
        line = column = 0;
        return;
    }
    auto it = std::upper_bound(starts_.begin(), starts_.end(), offset);
    std::size_t i = static_cast<std::size_t>(it - starts_.begin()) - 1;
    line = static_cast<std::uint32_t>(i + 1);
    column = static_cast<std::uint32_t>(offset - starts_[i] + 1);
}

Location SourceMap::locateOffset(std::uint64_t offset) const {
    Location loc;
    loc.offset = offset;
    if (!binary) lines.locate(offset, loc.line, loc.column);
    return loc;
}

Location SourceMap::locate(int layer, CellRef ref) const {
    if (layer < 0 || static_cast<std::size_t>(layer) >= layers.size() || !isCellKind(ref.kind)) return {};
    const auto& v = layers[static_cast<std::size_t>(layer)].cells[ref.kind];
    if (ref.index >= v.size()) return {};
    return locateOffset(v[ref.index]);
}

const char* readStatusName(ReadStatus s) noexcept {
    switch (s) {
        case ReadStatus::Ok: return "ok";
        case ReadStatus::IoError: return "io-error";
        case ReadStatus::SyntaxError: return "syntax-error";
        case ReadStatus::NotVac: return "not-vac";
        case ReadStatus::UnsupportedVersion: return "unsupported-version";
        case ReadStatus::LimitExceeded: return "limit-exceeded";
    }
    return "?";
}

ReadStatus readFile(const std::string& path, std::vector<char>& out, std::uint64_t maxBytes, Diagnostics& diags) {
    out.clear();
    if (util::isDirectory(path)) {
        diags.report(Code::IoError, "'" + path + "' is a directory, not a file");
        return ReadStatus::IoError;
    }
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) {
        diags.report(Code::IoError, "cannot open '" + path + "': " + std::strerror(errno));
        return ReadStatus::IoError;
    }
    ReadStatus status = ReadStatus::Ok;
    if (std::fseek(f, 0, SEEK_END) == 0) {
        long size = std::ftell(f);
        if (size >= 0 && static_cast<std::uint64_t>(size) > maxBytes) {
            diags.report(Code::LimitBytes, "'" + path + "' has " + std::to_string(size) +
                                               " bytes, more than the limit of " + std::to_string(maxBytes));
            std::fclose(f);
            return ReadStatus::LimitExceeded;
        }
        if (size > 0) out.resize(static_cast<std::size_t>(size) + 1);  // +1 sees EOF at once
        std::fseek(f, 0, SEEK_SET);
    }
    // Read straight into the buffer (no intermediate copy). The buffer is one byte larger
    // than the size the stream told, so a short read ends the loop at once.
    std::size_t used = 0;
    for (;;) {
        if (used == out.size()) {
            std::uint64_t cap = maxBytes < ~std::uint64_t{0} ? maxBytes + 1 : maxBytes;
            std::uint64_t grow = std::max<std::uint64_t>(used, 1u << 16);
            out.resize(static_cast<std::size_t>(std::min<std::uint64_t>(used + grow, cap)));
        }
        std::size_t want = out.size() - used;
        std::size_t n = std::fread(out.data() + used, 1, want, f);
        used += n;
        if (used > maxBytes) {
            diags.report(Code::LimitBytes,
                         "'" + path + "' is larger than the limit of " + std::to_string(maxBytes) + " bytes");
            status = ReadStatus::LimitExceeded;
            break;
        }
        if (n < want) {
            if (std::ferror(f)) {
                diags.report(Code::IoError, "error reading '" + path + "': " + std::strerror(errno));
                status = ReadStatus::IoError;
            }
            break;
        }
    }
    out.resize(used);
    std::fclose(f);
    return status;
}

}  // namespace vac
