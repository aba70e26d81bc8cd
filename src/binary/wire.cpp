#include "binary/wire.hpp"

namespace vac::binary {

namespace {

struct Cursor {
    const unsigned char* begin;
    const unsigned char* p;
    const unsigned char* end;

    std::uint64_t offset() const { return static_cast<std::uint64_t>(p - begin); }
    bool varint(std::uint64_t& v) {
        v = 0;
        for (int shift = 0; shift < 64; shift += 7) {
            if (p >= end) return false;
            unsigned char b = *p++;
            v |= static_cast<std::uint64_t>(b & 0x7F) << shift;
            if (!(b & 0x80)) return true;
        }
        return false;
    }
};

enum WireType { kVarint = 0, kFixed64 = 1, kLen = 2, kFixed32 = 5 };

// Calls f(field, wireType, valueBegin, valueEnd, tagOffset) for each field; false with an
// error for a malformed field.
template <class F>
bool fields(std::string_view bytes, std::uint64_t base, const std::string& path, WireError& err, F&& f) {
    const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
    Cursor c{b, b, b + bytes.size()};
    auto fail = [&](std::uint64_t at, std::string msg) {
        err.offset = base + at;
        err.path = path;
        err.message = std::move(msg);
        return false;
    };
    while (c.p < c.end) {
        std::uint64_t at = c.offset();
        std::uint64_t tag = 0;
        if (!c.varint(tag)) return fail(at, "the field tag is a truncated or overlong varint");
        std::uint64_t field = tag >> 3;
        unsigned type = static_cast<unsigned>(tag & 7);
        if (field == 0 || field > 536870911) return fail(at, "field number " + std::to_string(field) + " is invalid");
        const unsigned char* v = c.p;
        switch (type) {
            case kVarint: {
                std::uint64_t x;
                if (!c.varint(x)) return fail(c.offset(), "field " + std::to_string(field) + ": truncated varint");
                break;
            }
            case kFixed64:
                if (c.end - c.p < 8) return fail(c.offset(), "field " + std::to_string(field) + ": truncated 8-byte value");
                c.p += 8;
                break;
            case kFixed32:
                if (c.end - c.p < 4) return fail(c.offset(), "field " + std::to_string(field) + ": truncated 4-byte value");
                c.p += 4;
                break;
            case kLen: {
                std::uint64_t n = 0;
                if (!c.varint(n)) return fail(c.offset(), "field " + std::to_string(field) + ": truncated length");
                if (n > static_cast<std::uint64_t>(c.end - c.p))
                    return fail(at, "field " + std::to_string(field) + " declares " + std::to_string(n) +
                                        " bytes, but only " + std::to_string(c.end - c.p) + " are left in its message");
                v = c.p;
                c.p += n;
                break;
            }
            default: return fail(at, "field " + std::to_string(field) + " has wire type " + std::to_string(type) + ", which proto3 does not use");
        }
        if (!f(field, type, v, c.p, base + at)) return false;
    }
    return true;
}

const int kCellKinds[6] = {0, 1, 2, 4, 5, 6};

std::string_view view(const unsigned char* b, const unsigned char* e) {
    return std::string_view(reinterpret_cast<const char*>(b), static_cast<std::size_t>(e - b));
}

}  // namespace

bool walkPayload(std::string_view payload,
                 const std::function<bool(std::size_t, std::string_view, std::uint64_t)>& layer,
                 const std::function<bool(std::size_t, int, std::size_t, std::string_view, std::uint64_t)>& cell,
                 WireError& err) {
    const auto* begin = reinterpret_cast<const unsigned char*>(payload.data());
    std::size_t layers = 0;
    return fields(payload, 0, "", err, [&](std::uint64_t field, unsigned type, const unsigned char* b,
                                           const unsigned char* e, std::uint64_t at) {
        if (field != 4 || type != kLen) return true;  // Document.layers
        std::size_t li = layers++;
        if (!layer(li, view(b, e), at)) return false;
        std::size_t counts[6] = {0, 0, 0, 0, 0, 0};
        std::uint64_t layerBase = static_cast<std::uint64_t>(b - begin);
        return fields(view(b, e), layerBase, "layers[" + std::to_string(li) + "]", err,
                      [&](std::uint64_t f, unsigned t, const unsigned char* cb, const unsigned char* ce, std::uint64_t cellAt) {
                          if (t != kLen || f < 4 || f > 9) return true;  // Layer.key_vertices .. inbetween_faces
                          return cell(li, kCellKinds[f - 4], counts[f - 4]++, view(cb, ce), cellAt);
                      });
    });
}

}  // namespace vac::binary
