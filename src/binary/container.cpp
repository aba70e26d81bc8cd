// SPDX-License-Identifier: MIT
#include "binary/container.hpp"

#include <climits>
#include <cstring>

#include <zlib.h>

#include "binary/wire.hpp"

namespace vac::binary {

namespace {

std::uint64_t getLE(const char* p, int n) {
    std::uint64_t v = 0;
    for (int i = n - 1; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(p[i]);
    return v;
}

// Ends a zlib stream however the function leaves, std::bad_alloc included (zlib's state is
// not released otherwise).
template <int (*End)(z_streamp)>
struct StreamEnd {
    z_stream& zs;
    ~StreamEnd() { End(&zs); }
};

}  // namespace

Header decodeHeader(const char* b) {
    Header h;
    h.versionMajor = static_cast<std::uint16_t>(getLE(b + kOffVersionMajor, 2));
    h.versionMinor = static_cast<std::uint16_t>(getLE(b + kOffVersionMinor, 2));
    h.flags = static_cast<std::uint32_t>(getLE(b + kOffFlags, 4));
    h.compression = static_cast<std::uint32_t>(getLE(b + kOffCompression, 4));
    h.crc = static_cast<std::uint32_t>(getLE(b + kOffCrc, 4));
    h.storedLength = getLE(b + kOffStoredLength, 8);
    h.payloadLength = getLE(b + kOffPayloadLength, 8);
    return h;
}

void encodeHeader(const Header& h, char* out) {
    std::memcpy(out, kMagic, sizeof kMagic);
    wire::storeLittle(out + kOffVersionMajor, h.versionMajor, 2);
    wire::storeLittle(out + kOffVersionMinor, h.versionMinor, 2);
    wire::storeLittle(out + kOffFlags, h.flags, 4);
    wire::storeLittle(out + kOffCompression, h.compression, 4);
    wire::storeLittle(out + kOffCrc, h.crc, 4);
    wire::storeLittle(out + kOffStoredLength, h.storedLength, 8);
    wire::storeLittle(out + kOffPayloadLength, h.payloadLength, 8);
}

bool deflateBytes(std::string_view in, int level, std::string& out, std::string& error) {
    z_stream zs;
    std::memset(&zs, 0, sizeof zs);
    if (deflateInit(&zs, level) != Z_OK) {
        error = "zlib: cannot initialise deflate";
        return false;
    }
    StreamEnd<deflateEnd> end{zs};
    // Appended to `out`: capacity for the worst case up front, the size grown a step at a
    // time as deflate fills it (a resize zero-fills; untouched capacity costs no memory).
    // How input and output are handed over does not change the stream's bytes.
    constexpr std::size_t kStep = std::size_t{1} << 16;
    const std::size_t base = out.size();
    out.reserve(base + deflateBound(&zs, static_cast<uLong>(in.size() > ULONG_MAX ? ULONG_MAX : in.size())));
    std::size_t inLeft = in.size(), produced = 0;
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
    int rc = Z_OK;
    while (rc == Z_OK || rc == Z_BUF_ERROR) {
        if (zs.avail_in == 0 && inLeft > 0) {
            zs.avail_in = static_cast<uInt>(inLeft > UINT_MAX ? UINT_MAX : inLeft);
            inLeft -= zs.avail_in;
        }
        if (zs.avail_out == 0) {
            out.resize(out.size() + kStep);
            const std::size_t room = out.size() - base - produced;
            zs.next_out = reinterpret_cast<Bytef*>(&out[base + produced]);
            zs.avail_out = static_cast<uInt>(room > UINT_MAX ? UINT_MAX : room);
        }
        const uInt before = zs.avail_out;
        rc = deflate(&zs, inLeft == 0 ? Z_FINISH : Z_NO_FLUSH);
        produced += before - zs.avail_out;
    }
    if (rc != Z_STREAM_END) {
        out.resize(base);
        error = "zlib: deflate failed";
        return false;
    }
    out.resize(base + produced);
    return true;
}

InflateStatus inflateBytes(std::string_view in, char* out, std::size_t expected, std::string& message) {
    z_stream zs;
    std::memset(&zs, 0, sizeof zs);
    if (inflateInit(&zs) != Z_OK) {
        message = "zlib: cannot initialise inflate";
        return InflateStatus::Corrupt;
    }
    StreamEnd<inflateEnd> end{zs};
    const char* inNext = in.data();
    std::size_t inLeft = in.size();  // not yet handed to zlib
    char* outNext = out;
    std::size_t outLeft = expected;  // not yet handed to zlib
    char probe = 0;                  // one byte past the declared length: must stay unused
    bool probing = false;
    InflateStatus status = InflateStatus::Ok;
    for (;;) {
        if (zs.avail_in == 0 && inLeft > 0) {
            uInt n = static_cast<uInt>(inLeft > UINT_MAX ? UINT_MAX : inLeft);
            zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(inNext));
            zs.avail_in = n;
            inNext += n;
            inLeft -= n;
        }
        if (zs.avail_out == 0) {
            if (outLeft > 0) {
                uInt n = static_cast<uInt>(outLeft > UINT_MAX ? UINT_MAX : outLeft);
                zs.next_out = reinterpret_cast<Bytef*>(outNext);
                zs.avail_out = n;
                outNext += n;
                outLeft -= n;
            } else if (!probing) {
                probing = true;
                zs.next_out = reinterpret_cast<Bytef*>(&probe);
                zs.avail_out = 1;
            } else {
                message = "the zlib stream inflates to more than the declared " + std::to_string(expected) + " bytes";
                status = InflateStatus::TooLong;
                break;
            }
        }
        int rc = inflate(&zs, Z_NO_FLUSH);
        if (rc == Z_STREAM_END) {
            std::size_t produced = expected - outLeft - (probing ? 0 : zs.avail_out);
            if (probing && zs.avail_out == 0) {
                message = "the zlib stream inflates to more than the declared " + std::to_string(expected) + " bytes";
                status = InflateStatus::TooLong;
            } else if (produced < expected) {
                message = "the zlib stream ends after " + std::to_string(produced) +
                          " bytes, but the header declares " + std::to_string(expected);
                status = InflateStatus::EndsEarly;
            } else if (zs.avail_in > 0 || inLeft > 0) {
                message = std::to_string(zs.avail_in + inLeft) + " stored bytes follow the end of the zlib stream";
                status = InflateStatus::Corrupt;
            }
            break;
        }
        if (rc == Z_OK) continue;
        if (rc == Z_BUF_ERROR && zs.avail_in == 0 && inLeft == 0) {
            message = "the zlib stream is cut short: the stored bytes end before the stream does";
            status = InflateStatus::Cut;
            break;
        }
        if (rc == Z_BUF_ERROR) continue;  // more room or input is handed over above
        message = std::string("corrupt zlib stream: ") + (zs.msg ? zs.msg : "data error");
        status = InflateStatus::Corrupt;
        break;
    }
    return status;
}

}  // namespace vac::binary
