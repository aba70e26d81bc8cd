#include "vac/io.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "vac/xml.hpp"
#if VAC_HAVE_VAC_BINARY
#include "vac/binary.hpp"
#endif
#if VAC_HAVE_VAC_VPAINT
#include "vac/vpaint.hpp"
#endif

namespace vac {

const char* formatName(Format f) {
    switch (f) {
        case Format::Xml: return "xml";
        case Format::Binary: return "binary";
        case Format::Vec: return "vec";
        case Format::Unknown: break;
    }
    return "unknown";
}

namespace {

// The 8-byte signature of the binary container (spec 10.2).
constexpr char kBinaryMagic[8] = {'\x89', 'V', 'A', 'C', '\r', '\n', '\x1a', '\n'};

// Name of the root element, skipping the XML declaration, comments, PIs and a DOCTYPE.
std::string rootName(const char* p, const char* end) {
    if (end - p >= 3 && std::memcmp(p, "\xEF\xBB\xBF", 3) == 0) p += 3;
    for (int guard = 0; guard < 10000 && p < end; ++guard) {
        while (p < end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')) ++p;
        if (p >= end || *p != '<') return {};
        if (end - p >= 4 && std::memcmp(p, "<!--", 4) == 0) {
            const char* q = static_cast<const char*>(memmem(p + 4, static_cast<std::size_t>(end - p - 4), "-->", 3));
            if (!q) return {};
            p = q + 3;
        } else if (end - p >= 2 && (p[1] == '?' || p[1] == '!')) {
            const char* q = static_cast<const char*>(std::memchr(p, '>', static_cast<std::size_t>(end - p)));
            if (!q) return {};
            p = q + 1;
        } else {
            ++p;
            const char* s = p;
            while (p < end && *p != ' ' && *p != '>' && *p != '/' && *p != '\t' && *p != '\r' && *p != '\n') ++p;
            return std::string(s, p);
        }
    }
    return {};
}

}  // namespace

Format detectFormat(const char* data, std::size_t size) {
    if (size >= sizeof kBinaryMagic && std::memcmp(data, kBinaryMagic, sizeof kBinaryMagic) == 0)
        return Format::Binary;
    // A damaged signature (text-mode transfer, truncation) still starts with 89 'V' 'A' 'C':
    // the binary reader explains what happened (spec 10.2).
    if (size >= 4 && std::memcmp(data, kBinaryMagic, 4) == 0) return Format::Binary;
    std::string root = rootName(data, data + std::min<std::size_t>(size, 1 << 20));
    if (root == "vac") return Format::Xml;
    if (root == "vec") return Format::Vec;
    return Format::Unknown;
}

ReadResult readDocument(std::vector<char>&& bytes, const ReadOptions& options, Diagnostics& diags,
                        Format* detected) {
    Format f = detectFormat(bytes.data(), bytes.size());
    if (detected) *detected = f;
    switch (f) {
        case Format::Xml: return readXml(std::move(bytes), options, diags);
#if VAC_HAVE_VAC_BINARY
        case Format::Binary: return readBinary(std::string_view(bytes.data(), bytes.size()), options, diags);
#endif
#if VAC_HAVE_VAC_VPAINT
        case Format::Vec: return readVec(std::move(bytes), options, diags);
#endif
        case Format::Unknown: {
            // Let the XML reader explain what is wrong (empty, not XML, wrong root, ...).
            if (bytes.empty() || std::memchr(bytes.data(), '<', std::min<std::size_t>(bytes.size(), 64)))
                return readXml(std::move(bytes), options, diags);
            ReadResult r;
            r.status = ReadStatus::SyntaxError;
            diags.report(Code::XmlSyntax,
                         "the input is neither a .vac XML document, a .vac binary container nor a VPaint .vec file",
                         Location{0, 1, 1, ""});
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

ReadResult readDocumentFile(const std::string& path, const ReadOptions& options, Diagnostics& diags,
                            Format* detected) {
    std::vector<char> bytes;
    if (ReadStatus s = readFile(path, bytes, options.limits.maxBytes, diags); s != ReadStatus::Ok) {
        ReadResult r;
        r.status = s;
        return r;
    }
    return readDocument(std::move(bytes), options, diags, detected);
}

WriteResult encodeDocument(const Document& doc, const WriteOptions& options, std::string& out) {
    out.clear();
    WriteResult r;
    switch (options.format) {
        case Format::Xml: return writeXml(doc, out);
#if VAC_HAVE_VAC_BINARY
        case Format::Binary: return writeBinary(doc, BinaryWriteOptions{options.compress, options.level}, out);
#endif
#if VAC_HAVE_VAC_VPAINT
        case Format::Vec: {
            std::string error;
            if (!writeVec(doc, out, error)) {
                out.clear();
                r.fail(Code::UnwritableValue, error);
            }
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

bool encodeDocument(const Document& doc, const WriteOptions& options, std::string& out, std::string& error) {
    WriteResult r = encodeDocument(doc, options, out);
    if (!r.ok()) error = r.message();
    return r.ok();
}

bool writeFileAtomic(const std::string& path, const std::string& bytes, std::string& error) {
    std::string tmp = path + ".tmp-XXXXXX";
    std::vector<char> name(tmp.begin(), tmp.end());
    name.push_back('\0');
    int fd = mkstemp(name.data());
    if (fd < 0) {
        error = "cannot create a temporary file beside '" + path + "': " + std::strerror(errno);
        return false;
    }
    const char* p = bytes.data();
    std::size_t left = bytes.size();
    bool ok = true;
    while (left > 0) {
        ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            error = "cannot write '" + path + "': " + std::strerror(errno);
            ok = false;
            break;
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
    if (ok && ::fsync(fd) != 0) {
        error = "cannot flush '" + path + "': " + std::strerror(errno);
        ok = false;
    }
    if (::close(fd) != 0 && ok) {
        error = "cannot close '" + path + "': " + std::strerror(errno);
        ok = false;
    }
    // mkstemp creates 0600 files; give the result the usual permissions.
    if (ok) {
        mode_t mask = ::umask(0);
        ::umask(mask);
        ::chmod(name.data(), 0666 & ~mask);
    }
    if (ok && std::rename(name.data(), path.c_str()) != 0) {
        error = "cannot rename the temporary file to '" + path + "': " + std::strerror(errno);
        ok = false;
    }
    if (!ok) ::unlink(name.data());
    return ok;
}

WriteResult writeDocumentFile(const Document& doc, const std::string& path, const WriteOptions& options) {
    std::string bytes, error;
    WriteResult r = encodeDocument(doc, options, bytes);
    if (r.ok() && !writeFileAtomic(path, bytes, error)) r.fail(Code::IoError, error, -1, {}, WriteStatus::IoError);
    return r;
}

bool writeDocumentFile(const Document& doc, const std::string& path, const WriteOptions& options,
                       std::string& error) {
    WriteResult r = writeDocumentFile(doc, path, options);
    if (!r.ok()) error = r.message();
    return r.ok();
}

}  // namespace vac
