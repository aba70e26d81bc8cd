// SPDX-License-Identifier: MIT
// Issue 7, "Done when": the imported torus, sliced and drawn by our SVG renderer, against
// VPaint's own renders (shared/data/vpaint/renders). rsvg-convert rasterises our SVG at the
// canvas size; both images are composited on white and compared pixel by pixel: a pixel
// differs when a channel differs by more than the tolerance. Built only when the slice and
// SVG renderer (include/vac/svg.hpp) and libpng are available.
#if __has_include("vac/svg.hpp") && __has_include("vac/slice.hpp") && defined(VAC_HAVE_PNG)

#include <png.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "vac/slice.hpp"
#include "vac/svg.hpp"
#include "vac/validate.hpp"
#include "vpaint_util.hpp"

using namespace vac;

namespace {

struct Image {
    png_uint_32 width = 0, height = 0;
    std::vector<unsigned char> rgba;  // 8 bits per channel, composited on white below
};

bool readPng(const std::string& path, Image& img) {
    png_image p;
    std::memset(&p, 0, sizeof p);
    p.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&p, path.c_str())) return false;
    p.format = PNG_FORMAT_RGBA;
    img.width = p.width;
    img.height = p.height;
    img.rgba.assign(PNG_IMAGE_SIZE(p), 0);
    bool ok = png_image_finish_read(&p, nullptr, img.rgba.data(), 0, nullptr) != 0;
    png_image_free(&p);
    return ok;
}

// The colour a pixel shows on a white page.
void onWhite(const unsigned char* px, int out[3]) {
    int a = px[3];
    for (int k = 0; k < 3; ++k) out[k] = (px[k] * a + 255 * (255 - a) + 127) / 255;
}

// Share of pixels whose colour differs by more than `tolerance` in some channel.
double differingShare(const Image& a, const Image& b, int tolerance) {
    std::size_t n = static_cast<std::size_t>(a.width) * a.height, differ = 0;
    for (std::size_t i = 0; i < n; ++i) {
        int ca[3], cb[3];
        onWhite(&a.rgba[4 * i], ca);
        onWhite(&b.rgba[4 * i], cb);
        bool d = false;
        for (int k = 0; k < 3; ++k) d |= std::abs(ca[k] - cb[k]) > tolerance;
        differ += d;
    }
    return n ? static_cast<double>(differ) / static_cast<double>(n) : 1.0;
}

std::string outDir() {
    std::string dir = std::string(VAC_BINARY_DIR) + "/tests/vpaint-render";
    std::filesystem::create_directories(dir);
    return dir;
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

Document torus() {
    test::VecParsed p = test::importVecFile(test::torusPath("1.6"));
    EXPECT_TRUE(p.result.ok()) << test::dump(p.diags);
    return p.result.document;
}

}  // namespace

// Every frame 0..47 of the imported torus slices completely and validates; the contact sheet
// (build/tests/vpaint-render/torus-contact-sheet.svg) shows the rotating torus.
TEST(VpaintRender, EveryFrameSlicesAndValidates) {
    VAC_REQUIRE_TORUS();
    Document doc = torus();
    DocumentEvaluator ev(doc);
    std::vector<SliceResult> slices;
    for (int f = 0; f <= 47; ++f) {
        SliceResult s = ev.slice(f);
        EXPECT_TRUE(s.ok()) << "frame " << f;
        Diagnostics d;
        validate(s.document, ValidateOptions{}, d);
        EXPECT_FALSE(d.hasErrors()) << "frame " << f << "\n" << test::dump(d);
        EXPECT_GT(s.document.cellCount(), 0u);
        slices.push_back(std::move(s));
    }
    std::vector<ContactFrame> frames;
    for (int f = 0; f <= 47; f += 3)
        frames.push_back(ContactFrame{&slices[static_cast<std::size_t>(f)].document, double(f)});
    std::string sheet = vac::test::contactSheetOf(frames, 4);
    writeText(outDir() + "/torus-contact-sheet.svg", sheet);
    EXPECT_NE(sheet.find("t = 45"), std::string::npos);
}

// Our frames at 0, 12, 12.5, 24 and 47 against VPaint's PNGs.
TEST(VpaintRender, TorusAgainstVPaintRenders) {
    VAC_REQUIRE_TORUS();
    ASSERT_EQ(test::run("rsvg-convert --version"), 0) << "rsvg-convert is needed";
    Document doc = torus();
    DocumentEvaluator ev(doc);
    struct Frame {
        double t;
        const char* name;
    };
    const Frame frames[] = {
        {0, "torus_f0000"}, {12, "torus_f0012"}, {12.5, "torus_f0012p50"}, {24, "torus_f0024"}, {47, "torus_f0047"}};
    std::string dir = outDir();
    for (const Frame& f : frames) {
        SliceResult s = ev.slice(f.t);
        ASSERT_TRUE(s.ok()) << f.name;
        std::string svg = dir + "/" + f.name + ".svg", png = dir + "/" + f.name + ".png";
        writeText(svg, vac::test::svgOf(s.document));
        std::string out;
        ASSERT_EQ(test::run("rsvg-convert -w 300 -h 200 -o '" + png + "' '" + svg + "'", &out), 0) << out;
        Image ours, theirs;
        ASSERT_TRUE(readPng(png, ours)) << png;
        std::string ref = std::string(VAC_SHARED_DIR) + "/data/vpaint/renders/" + f.name + ".png";
        ASSERT_TRUE(readPng(ref, theirs)) << ref;
        ASSERT_EQ(ours.width, theirs.width);
        ASSERT_EQ(ours.height, theirs.height);
        double loose = differingShare(ours, theirs, 64), tight = differingShare(ours, theirs, 16);
        std::printf("[ figures  ] %s (t = %g): %.2f %% of pixels differ by more than 64, %.2f %% by more than 16\n",
                    f.name, f.t, 100.0 * loose, 100.0 * tight);
        RecordProperty(std::string(f.name) + "_differ_64", std::to_string(loose));
        // Measured: at most 0.04 % beyond 64 and 1.3 % beyond 16, all along stroke borders
        // (antialiasing, and VPaint's own resampling of inbetween curves, appendix A.4).
        EXPECT_LT(loose, 0.005) << f.name;
        EXPECT_LT(tight, 0.03) << f.name;
    }
}

#endif
