// SPDX-License-Identifier: MIT
// readBinary / writeBinary: the container checks of spec 10.2 and 10.3 in the order a
// reader must apply them, then the payload (spec 10.4, 10.5).
#include "vac/binary.hpp"

#include <algorithm>
#include <climits>
#include <cstdio>
#include <cstring>
#include <memory>

#include "binary/check.hpp"
#include "binary/codec.hpp"
#include "binary/container.hpp"
#include "binary/crc.hpp"
#include "binary/time_index.hpp"
#include "binary/wire.hpp"
#include "util/write_check.hpp"
#include "vac/version.hpp"

namespace vac {

namespace {

using namespace binary;

// The default zlib level (spec 10.3.2): on decimal-coded payloads a higher level saves little
// over level 1 and deflates much slower (figures: binary.md 10.7).
constexpr int kDefaultLevel = 1;

// A malformed payload gives BAD_PAYLOAD and nothing else, where it fails first (spec 10.5.4).
void reportMalformed(std::string_view payload, std::uint64_t base, Diagnostics& diags) {
    const WireError err = diagnoseMalformed(payload);
    Location loc;
    loc.offset = base + err.offset;
    loc.path = err.path;
    diags.report(Code::BadPayload, err.path.empty() ? err.message : err.path + ": " + err.message, loc);
}

// A full reader does not need the time index, but checks it (spec 10.9.6) so that a lying
// index does not go unnoticed: the entries as a range reader does on opening, then against
// every cell.
void checkIndexOnFullRead(std::string_view payload, const Document& doc, Diagnostics& diags) {
    std::vector<LayerExtent> layers;
    IndexBytes index;
    if (!topLevel(payload, layers, index) || !index.present()) return;
    Entries entries;
    std::size_t bad = entryNone;
    std::string why;
    Code code = Code::IndexRange;
    const bool opened = openEntries(index, entries, why);  // else a fault of the whole index
    if (opened && checkEntries(payload, layers, entries, bad, why)) {
        for (bad = 0; bad < entries.size(); ++bad) {
            const IndexEntry x = entries[bad];
            if (!checkChunk(payload.substr(x.offset, x.length), x, code, why)) break;
        }
        if (bad == entries.size()) {
            code = Code::IndexSpan;
            if (checkSpans(doc, entries, bad, why)) return;
        }
    } else if (opened) {
        why = "the entry " + why;
    }
    Location loc;
    loc.offset = kHeaderSize + static_cast<std::uint64_t>(index.bytes().data() - payload.data());
    loc.path = entryPath(index, bad);
    diags.report(code, loc.path + ": " + why, loc);
}

}  // namespace

namespace {

// Why a container is refused: the code, the status and where in the header.
struct Refusal {
    Code code = Code::BadMagic;
    ReadStatus status = ReadStatus::SyntaxError;
    std::uint64_t offset = 0;
    std::string message;
};

bool refuse(Refusal& r, Code code, ReadStatus status, std::uint64_t offset, std::string message) {
    r = Refusal{code, status, offset, std::move(message)};
    return false;
}

std::string versionOf(const Header& h) { return std::to_string(h.versionMajor) + "." + std::to_string(h.versionMinor); }

// Chapter 8: the input as given counts against the byte limit, as in XML; 10.2: the
// signature, then a whole fixed header.
bool checkFraming(std::string_view bytes, const Limits& lim, Refusal& r) {
    const std::size_t size = bytes.size();
    const char* b = bytes.data();
    if (size > lim.maxBytes)
        return refuse(
            r, Code::LimitBytes, ReadStatus::LimitExceeded, 0,
            "the input has " + std::to_string(size) + " bytes, more than the limit of " + std::to_string(lim.maxBytes));
    if (size < sizeof kMagic || std::memcmp(b, kMagic, sizeof kMagic) != 0) {
        if (size < sizeof kMagic && (size == 0 || std::memcmp(b, kMagic, size) == 0))
            return refuse(r, Code::Truncated, ReadStatus::SyntaxError, size,
                          "the input ends inside the 8-byte signature");
        if (size >= 4 && std::memcmp(b, kMagic, 4) == 0)
            return refuse(r, Code::BadMagic, ReadStatus::SyntaxError, 4,
                          "the signature's bytes 4-7 are not 0D 0A 1A 0A: the file was damaged, typically by a "
                          "text-mode transfer that converted line endings");
        return refuse(r, Code::BadMagic, ReadStatus::SyntaxError, 0,
                      "the input does not start with the .vac binary signature 89 56 41 43 0D 0A 1A 0A");
    }
    if (size < kHeaderSize)
        return refuse(r, Code::Truncated, ReadStatus::SyntaxError, size,
                      "the input ends after " + std::to_string(size) + " bytes, inside the " +
                          std::to_string(kHeaderSize) + "-byte header");
    return true;
}

// 10.3: the payload length against the stored length and the limits.
bool checkLengths(const Header& h, const Limits& lim, Refusal& r) {
    const bool zlib = h.compression == static_cast<std::uint32_t>(Compression::Zlib);
    if (!zlib && h.payloadLength != h.storedLength)
        return refuse(r, Code::BadCompressedData, ReadStatus::SyntaxError, kOffPayloadLength,
                      "the payload is stored uncompressed, but its two lengths differ (" +
                          std::to_string(h.storedLength) + " and " + std::to_string(h.payloadLength) + ")");
    const std::uint64_t ratio = lim.maxCompressionRatio;
    if (zlib && (h.payloadLength > lim.maxBytes || h.payloadLength / ratio > h.storedLength ||
                 (h.payloadLength / ratio == h.storedLength && h.payloadLength % ratio)))
        return refuse(r, Code::LimitDecompressed, ReadStatus::LimitExceeded, kOffPayloadLength,
                      "the payload inflates to " + std::to_string(h.payloadLength) + " bytes from " +
                          std::to_string(h.storedLength) + ": beyond the limit of " + std::to_string(lim.maxBytes) +
                          " bytes or the ratio limit of " + std::to_string(lim.maxCompressionRatio));
    if (h.payloadLength > static_cast<std::uint64_t>(INT_MAX))
        return refuse(r, Code::LimitBytes, ReadStatus::LimitExceeded, kOffPayloadLength,
                      "the payload has " + std::to_string(h.payloadLength) +
                          " bytes; one Protobuf message cannot exceed 2147483647");
    return true;
}

// 10.2, 10.3: the header's version, flags and compression, then its two lengths against
// the `left` bytes after the header and the limits.
bool checkHeader(const Header& h, std::uint64_t left, const Limits& lim, Refusal& r) {
    if (h.versionMajor != VAC_FORMAT_VERSION_MAJOR)
        return refuse(r, Code::UnsupportedVersion, ReadStatus::UnsupportedVersion, kOffVersionMajor,
                      "format version " + versionOf(h) + " is not supported: this reader reads " +
                          std::to_string(VAC_FORMAT_VERSION_MAJOR) + ".x");
    if (h.flags & ~kKnownFlags) {
        char hex[16];
        std::snprintf(hex, sizeof hex, "0x%08x", static_cast<unsigned>(h.flags & ~kKnownFlags));
        return refuse(r, Code::UnknownFlag, ReadStatus::SyntaxError, kOffFlags,
                      std::string("the header sets feature flags ") + hex + " that this reader does not know");
    }
    if (h.compression != static_cast<std::uint32_t>(Compression::None) &&
        h.compression != static_cast<std::uint32_t>(Compression::Zlib))
        return refuse(r, Code::UnknownCompression, ReadStatus::SyntaxError, kOffCompression,
                      "compression method " + std::to_string(h.compression) + " is not defined (0 none, 1 zlib)");
    if (h.storedLength > left)
        return refuse(r, Code::LengthBeyondFile, ReadStatus::SyntaxError, kOffStoredLength,
                      "the header declares a payload of " + std::to_string(h.storedLength) + " bytes, but only " +
                          std::to_string(left) + " follow the header (the file is cut short or the length is corrupt)");
    return checkLengths(h, lim, r);
}

// 10.2: the CRC-32 of the stored payload (a range reader may skip it: `checkCrc`).
bool checkChecksum(std::string_view stored, const Header& h, bool checkCrc, Refusal& r) {
    const std::uint32_t crc = checkCrc ? crc32Of(stored) : h.crc;
    if (crc == h.crc) return true;
    char msg[128];
    std::snprintf(msg, sizeof msg, "the CRC-32 of the stored payload is %08x, the header says %08x",
                  static_cast<unsigned>(crc), static_cast<unsigned>(h.crc));
    return refuse(r, Code::BadChecksum, ReadStatus::SyntaxError, kOffCrc, msg);
}

// The warnings of a container that is read: bytes after the payload, a newer minor version.
void reportContainerWarnings(const Header& h, std::uint64_t left, Diagnostics& diags) {
    if (h.storedLength < left) {
        Location loc;
        loc.offset = kHeaderSize + h.storedLength;
        diags.report(Code::TrailingBytes,
                     std::to_string(left - h.storedLength) + " bytes follow the payload the header declares", loc);
    }
    if (h.versionMinor > VAC_FORMAT_VERSION_MINOR) {
        Location loc;
        loc.offset = kOffVersionMinor;
        diags.report(Code::NewerMinorVersion,
                     "format version " + versionOf(h) + " is newer than this reader (" +
                         std::to_string(VAC_FORMAT_VERSION_MAJOR) + "." + std::to_string(VAC_FORMAT_VERSION_MINOR) +
                         "): fields this reader does not know are ignored",
                     loc);
    }
}

}  // namespace

ReadStatus binary::checkContainer(std::string_view bytes, const Limits& lim, bool checkCrc, Diagnostics& diags,
                                  Header& h) {
    Refusal r;
    if (checkFraming(bytes, lim, r)) {
        h = decodeHeader(bytes.data());
        const std::uint64_t left = bytes.size() - kHeaderSize;
        if (checkHeader(h, left, lim, r) &&
            checkChecksum(bytes.substr(kHeaderSize, static_cast<std::size_t>(h.storedLength)), h, checkCrc, r)) {
            reportContainerWarnings(h, left, diags);
            return ReadStatus::Ok;
        }
    }
    Location loc;
    loc.offset = r.offset;
    diags.report(r.code, std::move(r.message), loc);
    return r.status;
}

ReadResult readBinary(std::string_view bytes, const ReadOptions& options, Diagnostics& diags) {
    ReadResult r;
    r.sourceMap.binary = true;
    const Limits& lim = options.limits;
    auto fail = [&](Code code, ReadStatus status, std::uint64_t offset, std::string msg, std::string path = {}) {
        Location loc;
        loc.offset = offset;
        loc.path = std::move(path);
        diags.report(code, std::move(msg), loc);
        r.status = status;
        return std::move(r);
    };
    Header h;
    r.status = checkContainer(bytes, lim, true, diags, h);
    if (bytes.size() >= kHeaderSize && std::memcmp(bytes.data(), kMagic, sizeof kMagic) == 0) {
        r.document.versionMajor = h.versionMajor;
        r.document.versionMinor = h.versionMinor;
    }
    if (r.status != ReadStatus::Ok) return r;
    const bool newerMinor = h.versionMinor > VAC_FORMAT_VERSION_MINOR;
    const bool zlib = h.compression == static_cast<std::uint32_t>(Compression::Zlib);
    const std::string_view stored(bytes.data() + kHeaderSize, static_cast<std::size_t>(h.storedLength));

    // 10.3: inflate into exactly the declared length, never more.
    std::unique_ptr<char[]> inflated;
    std::string_view payload = stored;
    if (zlib) {
        inflated.reset(new char[static_cast<std::size_t>(h.payloadLength) + 1]);
        std::string why;
        switch (inflateBytes(stored, inflated.get(), static_cast<std::size_t>(h.payloadLength), why)) {
            case InflateStatus::Ok: break;
            case InflateStatus::Cut: return fail(Code::Truncated, ReadStatus::SyntaxError, kHeaderSize, why);
            default: return fail(Code::BadCompressedData, ReadStatus::SyntaxError, kHeaderSize, why);
        }
        payload = std::string_view(inflated.get(), static_cast<std::size_t>(h.payloadLength));
    }

    // First pass: well-formed, within the layer and cell limits (before the model allocates
    // anything for them, spec 8.3), and where each layer and cell starts. A malformed payload
    // is narrowed down by the same walk over the schema (spec 10.5.4).
    const Scan scan = scanPayload(payload, kHeaderSize, lim, r.sourceMap);
    if (scan.limited) return fail(scan.limit, ReadStatus::LimitExceeded, kHeaderSize + scan.limitAt, scan.limitMessage);
    bool wellFormed = scan.wellFormed;
    if (wellFormed) {
        DecodeContext ctx{options, diags, r, newerMinor, kHeaderSize, &scan.layers};
        wellFormed = decodePayload(payload, ctx);
    }
    if (wellFormed && !zlib) checkIndexOnFullRead(payload, r.document, diags);
    if (!wellFormed) {
        const auto major = r.document.versionMajor, minor = r.document.versionMinor;
        r.document = Document();
        r.document.versionMajor = major;
        r.document.versionMinor = minor;
        r.sourceMap = SourceMap();
        reportMalformed(payload, kHeaderSize, diags);
        r.status = ReadStatus::SyntaxError;
    }
    return r;
}

namespace {

// The container around a checked document; `error` says why when the encoder itself fails.
bool encodeBinary(const Document& doc, const WriteOptions& options, std::string& out, std::string& error) {
    const int level = options.level < 0 ? kDefaultLevel : options.level;  // 0-9: writeBinary checked it
    // Uncompressed, the payload is written in place after the header; compressed, it is
    // deflated from its own string into `out`.
    std::string payload;
    std::string& target = options.compress ? payload : out;
    target.assign(options.compress ? 0 : kHeaderSize, '\0');
    if (!encodePayload(doc, options.timeIndex ? std::max<std::size_t>(options.indexChunkCells, 1) : 0, options.threads,
                       target, error))
        return false;
    const std::size_t size = target.size() - (options.compress ? 0 : kHeaderSize);
    if (size > static_cast<std::size_t>(INT_MAX)) {
        error = "the document needs " + std::to_string(size) +
                " bytes of payload; one Protobuf message cannot exceed 2147483647";
        return false;
    }
    Header h;
    h.versionMajor = static_cast<std::uint16_t>(doc.versionMajor);
    h.versionMinor = static_cast<std::uint16_t>(doc.versionMinor);
    h.payloadLength = size;
    if (!options.compress) {
        h.storedLength = size;
        h.crc = crc32Of(std::string_view(out).substr(kHeaderSize));
        encodeHeader(h, &out[0]);
        return true;
    }
    out.assign(kHeaderSize, '\0');
    if (!deflateBytes(payload, level, out, error)) return false;
    h.compression = static_cast<std::uint32_t>(Compression::Zlib);
    h.storedLength = out.size() - kHeaderSize;
    h.crc = crc32Of(std::string_view(out).substr(kHeaderSize));
    encodeHeader(h, &out[0]);
    return true;
}

}  // namespace

WriteResult writeBinary(const Document& doc, const WriteOptions& options, std::string& out) {
    WriteResult result;
    out.clear();
    int level = options.level < 0 ? kDefaultLevel : options.level;
    if (level > 9) {
        result.fail(Code::UnsupportedFormat, "the zlib level must be 0-9, not " + std::to_string(options.level), -1, {},
                    WriteStatus::Unsupported);
        return result;
    }
    if (options.timeIndex && options.compress) {
        result.fail(Code::UnsupportedFormat,
                    "a time index is for uncompressed files only (spec 10.9.1): drop the compression or the index", -1,
                    {}, WriteStatus::Unsupported);
        return result;
    }
    detail::WriteRules rules;
    rules.orderIsPermutation = false;  // the payload holds any order, as the reader does (10.4.3)
    rules.curves = false;              // the encoder checks each sample as it codes it
    auto fullCheck = [&] {
        result = WriteResult();
        rules.curves = true;
        return detail::checkWritable(doc, rules, result);
    };
    if (!detail::checkWritable(doc, rules, result)) {
        fullCheck();  // the report of every problem, curves included
        return result;
    }
    std::string error;
    detail::AppendGuard guard(out);  // out is empty: a std::bad_alloc leaves it so
    const bool encoded = encodeBinary(doc, options, out, error);
    guard.done();
    if (!encoded) {
        out.clear();
        if (fullCheck()) result.fail(Code::UnwritableValue, error);  // else it says why
    }
    return result;
}

}  // namespace vac
