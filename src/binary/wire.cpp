// SPDX-License-Identifier: MIT
#include "binary/wire.hpp"

namespace vac::binary::wire {

void describe(WireError& err, std::uint64_t offset, const std::string& path, std::string message) {
    err.offset = offset;
    err.path = path;
    err.message = std::move(message);
}

Fault skipGroup(const Byte*& p, const Byte* end, std::uint32_t number, int depth) {
    if (--depth < 0) return Fault::Group;
    while (p < end) {
        Field x;
        const Fault f = next(p, end, x, depth);
        if (f == Fault::WireType && x.type == kEndGroup) return x.number == number ? Fault::None : Fault::Group;
        if (f != Fault::None) return Fault::Group;
    }
    return Fault::Group;  // no end tag
}

std::string faultMessage(Fault f, const Field& x) {
    const std::string field = "field " + std::to_string(x.number);
    switch (f) {
        case Fault::Tag: return "the field tag is a truncated or overlong varint";
        case Fault::FieldNumber: return "field number " + std::to_string(x.number) + " is not valid";
        case Fault::Varint: return field + ": truncated varint";
        case Fault::Fixed: return field + ": truncated fixed-size value";
        case Fault::Length: return field + ": truncated or overlong length";
        case Fault::PastEnd:
            return field + " declares " + std::to_string(x.value) + " bytes, but only " +
                   std::to_string(x.bytes.size()) + " are left in its message";
        case Fault::Group: return field + ": a malformed or unterminated group";
        case Fault::WireType:
            return field + " has wire type " + std::to_string(x.type) + ", which cannot start a field";
        case Fault::None: break;
    }
    return {};
}

}  // namespace vac::binary::wire
