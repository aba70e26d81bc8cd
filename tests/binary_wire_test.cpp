// SPDX-License-Identifier: MIT
// The reader's wire walker against libprotobuf, the independent oracle (spec 10.4.5 rule 6):
// on every binary file of the repository, every valid payload, their sub-messages and many
// mutations of them, the walker and libprotobuf agree on whether the bytes are a well-formed
// Document, Layer and cell message, each parsed on its own.
#if VAC_HAVE_BINARY
#include <cstdio>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "binary/check.hpp"
#include "binary/container.hpp"
#include "binary/wire.hpp"
#include "test_util.hpp"
#include "vac.pb.h"
#include "vac/binary.hpp"
#include "vac/xml.hpp"

using namespace vac;
using binary::Message;

namespace {

constexpr Message kMessages[] = {Message::Document,      Message::Layer,        Message::KeyVertex,
                                 Message::KeyEdge,       Message::KeyFace,      Message::InbetweenVertex,
                                 Message::InbetweenEdge, Message::InbetweenFace};
constexpr const char* kNames[] = {"Document", "Layer",           "KeyVertex",     "KeyEdge",
                                  "KeyFace",  "InbetweenVertex", "InbetweenEdge", "InbetweenFace"};

template <class T>
bool parses(const std::string& bytes) {
    T m;
    return m.ParseFromString(bytes);
}

bool libprotobufParses(Message m, const std::string& bytes) {
    switch (m) {
        case Message::Document: return parses<pb::Document>(bytes);
        case Message::Layer: return parses<pb::Layer>(bytes);
        case Message::KeyVertex: return parses<pb::KeyVertex>(bytes);
        case Message::KeyEdge: return parses<pb::KeyEdge>(bytes);
        case Message::KeyFace: return parses<pb::KeyFace>(bytes);
        case Message::InbetweenVertex: return parses<pb::InbetweenVertex>(bytes);
        case Message::InbetweenEdge: return parses<pb::InbetweenEdge>(bytes);
        case Message::InbetweenFace: return parses<pb::InbetweenFace>(bytes);
    }
    return false;
}

// libprotobuf 3.21 reads a 5-byte tag of 2^32 or more modulo 2^32, where spec 10.4.5 rule 6
// (and the walker) reject it. Such bytes (four continuation bytes, then a last byte of 0x10
// or more) are the one disagreement allowed, and only one way: libprotobuf accepting.
bool mayHoldAnOversizedTag(const std::string& b) {
    int run = 0;
    for (unsigned char c : b) {
        if (run >= 4 && c >= 0x10 && c < 0x80) return true;
        run = c >= 0x80 ? run + 1 : 0;
    }
    return false;
}

struct Agreement {
    std::size_t checked = 0, malformed = 0, excused = 0;

    void expect(const std::string& bytes, const std::string& what) {
        for (std::size_t i = 0; i < std::size(kMessages); ++i) {
            const bool ours = binary::wellFormed(kMessages[i], bytes);
            const bool theirs = libprotobufParses(kMessages[i], bytes);
            ++checked;
            malformed += !ours;
            if (ours != theirs && theirs && mayHoldAnOversizedTag(bytes)) {
                ++excused;
                continue;
            }
            EXPECT_EQ(ours, theirs) << what << " as a vac.pb." << kNames[i] << " (" << bytes.size() << " bytes)";
            if (ours != theirs) return;
        }
    }
    // The bytes, and each length-delimited field of their top two levels (layers, cells and
    // whatever else a mutation made of them).
    void expectWithParts(const std::string& bytes, const std::string& what) {
        expect(bytes, what);
        binary::WireError err;
        binary::wire::fields(bytes, 0, "", err, [&](std::uint64_t, unsigned t, const auto* b, const auto* e, auto) {
            if (t != binary::wire::kLen) return true;
            const std::string part(reinterpret_cast<const char*>(b), static_cast<std::size_t>(e - b));
            expect(part, what + " (a part)");
            binary::WireError inner;
            binary::wire::fields(
                part, 0, "", inner, [&](std::uint64_t, unsigned u, const auto* cb, const auto* ce, auto) {
                    if (u == binary::wire::kLen)
                        expect(std::string(reinterpret_cast<const char*>(cb), static_cast<std::size_t>(ce - cb)),
                               what + " (a part of a part)");
                    return true;
                });
            return true;
        });
    }
};

// The payload of a binary file, inflated when it is compressed; empty when the framing
// around it is broken or it inflates beyond 1 MiB (a decompression bomb).
std::string payloadOfFile(const std::string& file) {
    if (file.size() < binary::kHeaderSize || std::memcmp(file.data(), binary::kMagic, sizeof binary::kMagic) != 0)
        return {};
    const binary::Header h = binary::decodeHeader(file.data());
    if (h.storedLength > file.size() - binary::kHeaderSize || h.payloadLength > (std::uint64_t{1} << 20)) return {};
    const std::string_view stored(file.data() + binary::kHeaderSize, static_cast<std::size_t>(h.storedLength));
    if (h.compression == static_cast<std::uint32_t>(binary::Compression::None)) return std::string(stored);
    std::string out(static_cast<std::size_t>(h.payloadLength), '\0');
    std::string why;
    if (binary::inflateBytes(stored, &out[0], out.size(), why) != binary::InflateStatus::Ok) return {};
    return out;
}

std::vector<std::string> repositoryPayloads() {
    std::vector<std::string> out;
    for (const char* dir : {"conformance", "fuzz/regressions", "tests/data"})
        for (const std::string& f : test::filesIn(dir, ".vacb")) {
            std::string p = payloadOfFile(test::readText(f));
            if (!p.empty()) out.push_back(std::move(p));
        }
    for (const char* dir : {"conformance/valid", "fuzz/regressions"})
        for (const std::string& f : test::filesIn(dir, ".vac")) {
            auto parsed = test::parseXml(test::readText(f));
            std::string bytes;
            if (parsed.result.ok() && writeBinary(parsed.result.document, WriteOptions{Format::Binary}, bytes).ok())
                out.push_back(bytes.substr(kBinaryHeaderSize));
        }
    return out;
}

// A hand-written field: tag then value bytes.
std::string varint(std::uint64_t v) {
    std::string out;
    for (; v >= 0x80; v >>= 7) out += static_cast<char>((v & 0x7F) | 0x80);
    return out + static_cast<char>(v);
}
std::string tag(std::uint32_t field, unsigned type) { return varint((std::uint64_t{field} << 3) | type); }
std::string len(std::uint32_t field, const std::string& b) { return tag(field, 2) + varint(b.size()) + b; }
std::string groups(int depth) {
    std::string g;
    for (int i = 0; i < depth; ++i) g = tag(100, 3) + g + tag(100, 4);
    return g;
}

}  // namespace

TEST(BinaryWalker, AgreesWithLibprotobufOnEveryBinaryFileOfTheRepository) {
    const std::vector<std::string> payloads = repositoryPayloads();
    ASSERT_GE(payloads.size(), 40u);
    Agreement a;
    for (const std::string& p : payloads) a.expectWithParts(p, "a repository payload");
    EXPECT_EQ(a.excused, 0u);
}

TEST(BinaryWalker, AgreesWithLibprotobufOnMutatedPayloads) {
    std::vector<std::string> payloads;
    for (std::string& p : repositoryPayloads())
        if (p.size() <= 4096) payloads.push_back(std::move(p));  // small ones: many rounds in little time
    ASSERT_GE(payloads.size(), 40u);
    std::mt19937_64 rng(15);
    Agreement a;
    for (int round = 0; round < 20000; ++round) {
        std::string p = payloads[rng() % payloads.size()];
        if (p.empty()) continue;
        const int edits = 1 + static_cast<int>(rng() % 3);
        for (int k = 0; k < edits && !p.empty(); ++k) {
            const std::size_t at = rng() % p.size();
            switch (rng() % 5) {
                case 0: p[at] = static_cast<char>(rng()); break;
                case 1: p[at] = static_cast<char>(p[at] ^ (1 << (rng() % 8))); break;
                case 2: p.insert(at, 1, static_cast<char>(rng())); break;
                case 3: p.erase(at, 1 + rng() % 3); break;
                default: p.resize(at); break;
            }
        }
        a.expectWithParts(p, "round " + std::to_string(round));
    }
    // The mutations reach both answers, and the allowed disagreement stays rare.
    std::printf("%zu checks, %zu malformed, %zu excused\n", a.checked, a.malformed, a.excused);
    EXPECT_GT(a.malformed, a.checked / 50);
    EXPECT_LT(a.malformed, a.checked);
    EXPECT_LT(a.excused * 100, a.checked);
}

TEST(BinaryWalker, AgreesWithLibprotobufOnTheEdgesOfRule6) {
    Agreement a;
    const std::string ten(9, '\x80');
    const std::vector<std::string> cases = {
        tag(1, 0) + ten + "\x01",                            // a 10-byte varint
        tag(1, 0) + ten + "\x80\x01",                        // an 11-byte varint
        std::string("\x88\x80\x80\x80\x00\x00", 6),          // a 5-byte tag
        std::string("\x88\x80\x80\x80\x80\x00\x00", 7),      // a 6-byte tag
        std::string("\xf8\xff\xff\xff\x0f\x00", 6),          // the largest field number
        tag(1, 2) + std::string("\xff\xff\xff\xff\x07", 5),  // a length of 2^31 - 1, past the end
        tag(1, 2) + std::string("\x80\x80\x80\x80\x08", 5),  // a length of 2^31
        tag(1, 4),
        tag(1, 6),
        tag(1, 7),
        std::string(1, '\0'),
        tag(5, 1) + "1234567",
        tag(5, 5) + "123",
        tag(100, 3) + tag(100, 4),
        tag(100, 3) + tag(101, 4),
        tag(100, 3),
        len(8, "\x80"),
        len(9, "1234567"),
        len(9, "12345678"),  // packed arrays of KeyVertex
        len(10, "\x80"),
        len(12, ten + "\x80\x01"),                 // of Layer
        len(15, len(1, len(1, "a") + tag(2, 7))),  // an Extras / Attribute at fault
        len(1, "\x80"),
        len(2, "\x80"),
        len(3, "\x80"),
        len(4, "\x80"),
        len(5, "\x80"),
        len(7, "\x80"),
    };
    for (const std::string& c : cases) a.expectWithParts(c, "edge case");
    // Nesting: groups alone, and inside a layer, a cell and a cell's extras inside a document.
    for (int depth : {96, 97, 98, 99, 100, 101, 102}) {
        a.expect(groups(depth), "groups " + std::to_string(depth) + " deep");
        a.expect(len(4, groups(depth)), "groups " + std::to_string(depth) + " deep in a layer");
        a.expect(len(4, len(4, groups(depth))), "groups " + std::to_string(depth) + " deep in a cell");
        a.expect(len(4, len(4, len(15, groups(depth)))),
                 "groups " + std::to_string(depth) + " deep in a cell's extras");
        a.expect(len(5, len(15, len(1, groups(depth)))), "groups " + std::to_string(depth) + " deep in an attribute");
    }
    EXPECT_EQ(a.excused, 0u);
    // The one disagreement: a tag of 2^32 + 8 is malformed for the reader (libprotobuf 3.21 reads field 1).
    EXPECT_FALSE(binary::wellFormed(Message::KeyVertex, std::string("\x88\x80\x80\x80\x10\x00", 6)));
}

#endif  // VAC_HAVE_BINARY
