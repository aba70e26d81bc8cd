// Builds the seed corpora of the fuzz targets from conformance files: every .vac and .vec
// found under the directories given is read, and each document that reads is written in
// every encoding this build has, into <out>/<target>/. Used by build_corpus.sh and by the
// fuzz.seeds CTest fixture.
//   vac_fuzz_seeds OUT_DIR INPUT_DIR...
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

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

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: vac_fuzz_seeds OUT_DIR INPUT_DIR...\n");
        return 2;
    }
    fs::path out(argv[1]);
    const char* targets[] = {"xml", "binary", "roundtrip", "vec", "xml_differential"};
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
        if (f != vac::Format::Binary) written += save(out / "xml_differential" / (stem + in.extension().string()), bytes);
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
        for (const Encoding& e : encodings) {
            vac::WriteOptions wo;
            wo.format = e.format;
            wo.compress = e.compress;
            std::string encoded, error;
            if (!vac::encodeDocument(r.document, wo, encoded, error)) continue;
            written += save(out / e.target / (stem + e.suffix), encoded);
            if (e.format != vac::Format::Binary) written += save(out / "xml_differential" / (stem + e.suffix), encoded);
            if (e.format == vac::Format::Binary) written += save(out / "roundtrip" / (stem + e.suffix), encoded);
        }
    }
    std::printf("%zu inputs, %zu seed files in %s\n", inputs.size(), written, out.string().c_str());
    return inputs.empty() ? 1 : 0;
}
