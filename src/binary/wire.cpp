// SPDX-License-Identifier: MIT
#include "binary/wire.hpp"

namespace vac::binary::wire {

void describe(WireError& err, std::uint64_t offset, const std::string& path, std::string message) {
    err.offset = offset;
    err.path = path;
    err.message = std::move(message);
}

bool skipGroup(const unsigned char*& p, const unsigned char* end, std::uint64_t number, int depth) {
    if (--depth < 0) return false;
    while (p < end) {
        std::uint64_t t = 0, n = 0;
        if (!tag(p, end, t)) return false;
        switch (static_cast<unsigned>(t & 7)) {
            case kVarint:
                if (!varint(p, end, n)) return false;
                break;
            case kFixed64:
            case kFixed32: {
                std::size_t size = (t & 7) == kFixed64 ? 8 : 4;
                if (static_cast<std::size_t>(end - p) < size) return false;
                p += size;
                break;
            }
            case kLen:
                if (!length(p, end, n)) return false;
                p += n;
                break;
            case kStartGroup:
                if (!skipGroup(p, end, t >> 3, depth)) return false;
                break;
            case kEndGroup: return (t >> 3) == number;
            default: return false;
        }
    }
    return false;  // no end tag
}

}  // namespace vac::binary::wire
