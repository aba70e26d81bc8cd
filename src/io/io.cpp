// SPDX-License-Identifier: MIT
#include "vac/io.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "util/platform.hpp"
#include "vac/xml.hpp"
#if VAC_HAVE_VAC_BINARY
#include "vac/binary.hpp"
#endif
#if VAC_HAVE_VAC_VPAINT
#include "vac/vpaint.hpp"
#endif

namespace vac {

namespace {

// The 8-byte signature of the binary container (spec 10.2).
constexpr char kBinaryMagic[8] = {'\x89', 'V', 'A', 'C', '\r', '\n', '\x1a', '\n'};

// Name of the root element, skipping the XML declaration, comments, PIs and a DOCTYPE;
// `tag` is set to the '<' of its start tag.
std::string rootName(const char* p, const char* end, const char*& tag) {
    if (end - p >= 3 && std::memcmp(p, "\xEF\xBB\xBF", 3) == 0) p += 3;
    for (int guard = 0; guard < 10000 && p < end; ++guard) {
        while (p < end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')) ++p;
        if (p >= end || *p != '<') return {};
        if (end - p >= 4 && std::memcmp(p, "<!--", 4) == 0) {
            const std::string_view rest(p + 4, static_cast<std::size_t>(end - p - 4));
            const std::size_t close = rest.find("-->");
            if (close == std::string_view::npos) return {};
            p = rest.data() + close + 3;
        } else if (end - p >= 2 && (p[1] == '?' || p[1] == '!')) {
            const char* q = static_cast<const char*>(std::memchr(p, '>', static_cast<std::size_t>(end - p)));
            if (!q) return {};
            p = q + 1;
        } else {
            tag = p++;
            const char* s = p;
            while (p < end && *p != ' ' && *p != '>' && *p != '/' && *p != '\t' && *p != '\r' && *p != '\n') ++p;
            return std::string(s, p);
        }
    }
    return {};
}

bool startsWith(const char* data, std::size_t size, const char* sig, std::size_t n) {
    return size >= n && std::memcmp(data, sig, n) == 0;
}

// Why the input is not a .vac document (spec 7.1.1), or "" when the XML reader decides: the
// input starts with '<' after an optional UTF-8 byte-order mark and whitespace, or with a
// UTF-16 or UTF-32 byte-order mark (an encoding 7.1 refuses with its own code).
std::string notVacReason(const char* data, std::size_t size, std::uint64_t& at) {
    at = 0;
    if (size == 0) return "the input is empty: it is not a .vac document";
    const char* p = data;
    const char* end = data + size;
    if (startsWith(p, size, "\xEF\xBB\xBF", 3)) p += 3;
    else if (startsWith(p, size, "\xFE\xFF", 2) || startsWith(p, size, "\xFF\xFE", 2) ||
             startsWith(p, size, "\0\0\xFE\xFF", 4))
        return {};
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')) ++p;
    if (p == end) return "the input holds only whitespace: it is not a .vac document";
    if (*p == '<') {
        const char* tag = p;
        std::string root = rootName(p, data + std::min<std::size_t>(size, 1 << 20), tag);
        if (root.empty()) return {};  // no start tag found: malformed or cut-short XML
        at = static_cast<std::uint64_t>(tag - data);
        return "the root element is <" + root + ">, not <vac>: the input is XML but not a .vac document";
    }
    struct Known {
        const char* signature;
        std::size_t size;
        const char* name;
    };
    static const Known kKnown[] = {
        {"\x89PNG\r\n\x1a\n", 8, "a PNG image"}, {"\xFF\xD8\xFF", 3, "a JPEG image"}, {"GIF8", 4, "a GIF image"},
        {"%PDF-", 5, "a PDF document"},          {"PK\x03\x04", 4, "a ZIP archive"},  {"\x1F\x8B", 2, "a gzip stream"},
    };
    for (const Known& k : kKnown)
        if (startsWith(data, size, k.signature, k.size))
            return std::string("the input is ") + k.name + ", not a .vac document";
    return "the input is neither XML (it does not start with '<') nor a .vac binary container (it has "
           "no signature): it is not a .vac document";
}

}  // namespace

Format detectFormat(const char* data, std::size_t size) {
    if (size >= sizeof kBinaryMagic && std::memcmp(data, kBinaryMagic, sizeof kBinaryMagic) == 0) return Format::Binary;
    // A damaged signature (text-mode transfer, truncation) still starts with 89 'V' 'A' 'C':
    // the binary reader explains what happened (spec 10.2).
    if (size >= 4 && std::memcmp(data, kBinaryMagic, 4) == 0) return Format::Binary;
    // So does an input cut inside the signature (spec 7.1.1).
    if (size > 0 && size < 4 && std::memcmp(data, kBinaryMagic, size) == 0) return Format::Binary;
    const char* tag = data;
    std::string root = rootName(data, data + std::min<std::size_t>(size, 1 << 20), tag);
    if (root == "vac") return Format::Xml;
    if (root == "vec") return Format::Vec;
    return Format::Unknown;
}

namespace {

// The reader of format f (detected from `bytes`), which it consumes.
ReadResult readAs(Format f, std::vector<char>&& bytes, const ReadOptions& options, Diagnostics& diags) {
    switch (f) {
        case Format::Xml: return readXml(std::move(bytes), options, diags);
#if VAC_HAVE_VAC_BINARY
        case Format::Binary: return readBinary(std::string_view(bytes.data(), bytes.size()), options, diags);
#endif
#if VAC_HAVE_VAC_VPAINT
        case Format::Vec: return readVec(std::move(bytes), options, diags);
#endif
        case Format::Unknown: {
            // Spec 7.1.1: what is XML (or may be, in an encoding the XML reader refuses) is the
            // XML reader's to explain; everything else is not a .vac at all.
            std::uint64_t at = 0;
            std::string why = notVacReason(bytes.data(), bytes.size(), at);
            if (why.empty()) return readXml(std::move(bytes), options, diags);
            ReadResult r;
            r.status = ReadStatus::NotVac;
            Location loc;
            loc.offset = at;
            LineIndex(bytes.data(), static_cast<std::size_t>(at)).locate(at, loc.line, loc.column);
            diags.report(Code::NotVac, std::move(why), std::move(loc));
            return r;
        }
        default: break;
    }
    ReadResult r;
    r.status = ReadStatus::SyntaxError;
    diags.report(Code::XmlSyntax, std::string("this build of libvac cannot read the ") + formatName(f) + " encoding",
                 Location{0, 1, 1, ""});
    return r;
}

}  // namespace

ReadResult readDocument(std::vector<char>&& bytes, const ReadOptions& options, Diagnostics& diags, Format* detected) {
    const Format f = detectFormat(bytes.data(), bytes.size());
    if (detected) *detected = f;
    return readAs(f, std::move(bytes), options, diags);
}

ReadResult readDocument(std::string_view bytes, const ReadOptions& options, Diagnostics& diags, Format* detected) {
    const Format f = detectFormat(bytes.data(), bytes.size());
    if (detected) *detected = f;
#if VAC_HAVE_VAC_BINARY
    if (f == Format::Binary) return readBinary(bytes, options, diags);
#endif
    return readAs(f, std::vector<char>(bytes.begin(), bytes.end()), options, diags);
}

ReadResult readDocumentFile(const std::string& path, const ReadOptions& options, Diagnostics& diags, Format* detected) {
    std::vector<char> bytes;
    if (ReadStatus s = readFile(path, bytes, options.limits.maxBytes, diags); s != ReadStatus::Ok) {
        ReadResult r;
        r.status = s;
        return r;
    }
    return readDocument(std::move(bytes), options, diags, detected);
}

WriteResult encodeDocument(const Document& doc, const WriteOptions& options, std::string& out,
                           std::vector<std::string>* lost) {
    out.clear();
    if (lost) lost->clear();
    WriteResult r;
    switch (options.format) {
        case Format::Xml: return writeXml(doc, out);
#if VAC_HAVE_VAC_BINARY
        case Format::Binary: return writeBinary(doc, options, out);
#endif
#if VAC_HAVE_VAC_VPAINT
        case Format::Vec: {
            VecWriteReport report;
            r = writeVec(doc, options, out, &report);
            if (r.ok() && lost) *lost = std::move(report.lost);
            return r;
        }
#endif
        default: break;
    }
    r.fail(Code::UnsupportedFormat,
           std::string("this build of libvac cannot write the ") + formatName(options.format) + " encoding", -1, {},
           WriteStatus::Unsupported);
    return r;
}

WriteResult writeFileAtomic(const std::string& path, const std::string& bytes) {
    WriteResult r;
    std::string error;
    if (!util::writeFileAtomically(path, bytes, error))
        r.fail(Code::IoError, std::move(error), -1, {}, WriteStatus::IoError);
    return r;
}

WriteResult writeDocumentFile(const Document& doc, const std::string& path, const WriteOptions& options,
                              std::vector<std::string>* lost) {
    std::string bytes;
    WriteResult r = encodeDocument(doc, options, bytes, lost);
    if (r.ok()) r = writeFileAtomic(path, bytes);
    return r;
}

}  // namespace vac
