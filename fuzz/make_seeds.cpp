// SPDX-License-Identifier: MIT
// Builds the seed corpora of the fuzz targets from conformance files: every .vac and .vec
// found under the directories given is read, and each document that reads is written in
// every encoding this build has, into <out>/<target>/. Used by build_corpus.sh and by the
// fuzz.seeds CTest fixture.
//   vac_fuzz_seeds OUT_DIR INPUT_DIR...
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "vac/binary.hpp"
#include "vac/io.hpp"
#include "vac/xml.hpp"

namespace fs = std::filesystem;

namespace {

bool save(const fs::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return static_cast<bool>(out);
}

std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Documents of extreme but finite numbers (spec 6.14.1): positions near the largest double
// over ordinary and tiny time spans, whose interpolation overflows; and byte strings that
// steer fuzz_extreme's draws to its extreme pools.
std::size_t extremeSeeds(const fs::path& out) {
    const char* head = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<vac version=\"1.0\">\n  <layer>\n";
    const char* tail = "  </layer>\n</vac>\n";
    struct Seed {
        const char* name;
        std::string cells;
    };
    const Seed seeds[] = {
        {"extreme-tangent.vac",
         "    <key-vertex id=\"1\" time=\"0\" position=\"1e308 0\"/>\n"
         "    <key-vertex id=\"2\" time=\"1\" position=\"-1e308 0\"/>\n"
         "    <inbetween-vertex id=\"3\" before=\"1\" after=\"2\"/>\n"},
        {"extreme-tiny-span.vac",
         "    <key-vertex id=\"1\" time=\"0\" position=\"1e300 -1e300\"/>\n"
         "    <key-vertex id=\"2\" time=\"1e-300\" position=\"-1e300 1e300\"/>\n"
         "    <inbetween-vertex id=\"3\" before=\"1\" after=\"2\"/>\n"},
        {"extreme-edge.vac",
         "    <key-vertex id=\"1\" time=\"0\" position=\"1.7976931348623157e308 0\"/>\n"
         "    <key-vertex id=\"2\" time=\"0\" position=\"-1.7976931348623157e308 4.9e-324\"/>\n"
         "    <key-open-edge id=\"3\" time=\"0\" start=\"1\" end=\"2\" curve=\"1.7976931348623157e308,0,1 "
         "-1.7976931348623157e308,4.9e-324,-0\"/>\n"
         "    <key-vertex id=\"4\" time=\"1\" position=\"-1e308 1e-308\"/>\n"
         "    <key-vertex id=\"5\" time=\"1\" position=\"1e308 0\"/>\n"
         "    <key-open-edge id=\"6\" time=\"1\" start=\"4\" end=\"5\" curve=\"-1e308,1e-308,1 1e308,0,1\"/>\n"
         "    <inbetween-vertex id=\"7\" before=\"1\" after=\"4\"/>\n"
         "    <inbetween-vertex id=\"8\" before=\"2\" after=\"5\"/>\n"
         "    <inbetween-open-edge id=\"9\" before=\"3+\" after=\"6+\" start=\"7\" end=\"8\"/>\n"},
    };
    std::size_t n = 0;
    for (const Seed& s : seeds) {
        std::string text = head + s.cells + tail;
        n += save(out / "xml" / s.name, text) + save(out / "roundtrip" / s.name, text);
    }
    // fuzz_extreme draws four bytes at a time; small values pick its pools of extremes.
    for (unsigned k = 0; k < 20; ++k) {
        std::string bytes;
        for (unsigned j = 0; j < 96; ++j) {
            std::uint32_t v = (k * 7 + j * 13) % 41;
            bytes.append(reinterpret_cast<const char*>(&v), 4);
        }
        n += save(out / "extreme" / ("pools-" + std::to_string(k)), bytes);
    }
    return n;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: vac_fuzz_seeds OUT_DIR INPUT_DIR...\n");
        return 2;
    }
    fs::path out(argv[1]);
    const char* targets[] = {"xml", "binary", "roundtrip", "vec", "xml_differential", "extreme", "time_index"};
    for (const char* t : targets) fs::create_directories(out / t);
    std::vector<fs::path> inputs;
    for (int i = 2; i < argc; ++i) {
        std::error_code ec;
        if (!fs::is_directory(argv[i], ec)) continue;
        for (auto it = fs::recursive_directory_iterator(argv[i], ec); !ec && it != fs::recursive_directory_iterator();
             it.increment(ec)) {
            std::string ext = it->path().extension().string();
            if (it->is_regular_file() && (ext == ".vac" || ext == ".vec")) inputs.push_back(it->path());
        }
    }
    std::size_t written = 0;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        const fs::path& in = inputs[i];
        // A name unique across input directories: index plus the file's own name.
        std::string stem = std::to_string(i) + "-" + in.stem().string();
        std::string bytes = slurp(in);
        std::vector<char> buf(bytes.begin(), bytes.end());
        vac::Diagnostics d;
        vac::Format f = vac::Format::Unknown;
        vac::ReadResult r = vac::readDocument(std::move(buf), vac::ReadOptions{}, d, &f);
        // The file itself seeds the target of its own encoding (invalid ones too: they reach
        // the error paths) and the differential target.
        const char* own = f == vac::Format::Vec ? "vec" : f == vac::Format::Binary ? "binary" : "xml";
        written += save(out / own / (stem + in.extension().string()), bytes);
        written += save(out / "roundtrip" / (stem + in.extension().string()), bytes);
        // .vac XML and VPaint's .vec are both XML: both seed the comparison with libxml2.
        if (f != vac::Format::Binary)
            written += save(out / "xml_differential" / (stem + in.extension().string()), bytes);
        if (!r.ok()) continue;
        struct Encoding {
            vac::Format format;
            bool compress;
            const char* target;
            const char* suffix;
        };
        const Encoding encodings[] = {{vac::Format::Xml, false, "xml", ".canonical.vac"},
                                      {vac::Format::Binary, false, "binary", ".vacb"},
                                      {vac::Format::Binary, true, "binary", ".z.vacb"},
                                      {vac::Format::Vec, false, "vec", ".export.vec"}};
#if VAC_FUZZ_HAVE_BINARY
        {  // the time index (spec 10.9), in small chunks so that a seed has several
            vac::WriteOptions bo;
            bo.timeIndex = true;
            bo.indexChunkCells = 4;
            std::string encoded;
            if (vac::writeBinary(r.document, bo, encoded).ok())
                written += save(out / "time_index" / (stem + ".ix.vacb"), encoded);
        }
#endif
        for (const Encoding& e : encodings) {
            vac::WriteOptions wo;
            wo.format = e.format;
            wo.compress = e.compress;
            std::string encoded;
            if (!vac::encodeDocument(r.document, wo, encoded)) continue;
            written += save(out / e.target / (stem + e.suffix), encoded);
            if (e.format != vac::Format::Binary) written += save(out / "xml_differential" / (stem + e.suffix), encoded);
            if (e.format == vac::Format::Binary) written += save(out / "roundtrip" / (stem + e.suffix), encoded);
        }
    }
    written += extremeSeeds(out);
    std::printf("%zu inputs, %zu seed files in %s\n", inputs.size(), written, out.string().c_str());
    return inputs.empty() ? 1 : 0;
}
