// SPDX-License-Identifier: MIT
// The conformance suite covers the catalogue: every code has an invalid file or a documented
// "noFile" reason (conformance/manifest.json), and every file reports exactly the codes and
// blamed cells the manifest's SHOULD level expects, read with the limits the entry declares
// (the check of conformance/run_conformance.py, in process, so that it runs under the
// sanitizers too).
#include <cctype>
#include <cstdint>
#include <map>
#include <memory>
#include <set>

#include <gtest/gtest.h>

#include "test_util.hpp"
#include "vac/io.hpp"
#include "vac/validate.hpp"

using namespace vac;

namespace {

// Just enough JSON for the manifest: objects, arrays, strings, numbers, true/false/null.
struct Json {
    enum Type { Null, Bool, Number, String, Array, Object } type = Null;
    bool b = false;
    double n = 0;
    std::string s;
    std::vector<Json> a;
    std::map<std::string, Json> o;
    const Json& operator[](const std::string& k) const {
        static const Json none;
        auto it = o.find(k);
        return it == o.end() ? none : it->second;
    }
};

struct Parser {
    const std::string& t;
    std::size_t i = 0;
    bool ok = true;
    void ws() {
        while (i < t.size() && std::isspace(static_cast<unsigned char>(t[i]))) ++i;
    }
    bool eat(char c) {
        ws();
        if (i < t.size() && t[i] == c) {
            ++i;
            return true;
        }
        return false;
    }
    std::string str() {
        std::string out;
        if (!eat('"')) {
            ok = false;
            return out;
        }
        while (i < t.size() && t[i] != '"') {
            if (t[i] == '\\' && i + 1 < t.size()) {
                ++i;
                char c = t[i];
                out += c == 'n' ? '\n' : c == 't' ? '\t' : c;  // enough for the manifest
            } else {
                out += t[i];
            }
            ++i;
        }
        ++i;
        return out;
    }
    Json value() {
        Json v;
        ws();
        if (i >= t.size()) {
            ok = false;
        } else if (t[i] == '{') {
            ++i;
            v.type = Json::Object;
            if (eat('}')) return v;
            do {
                std::string k = str();
                if (!eat(':')) ok = false;
                v.o[k] = value();
            } while (ok && eat(','));
            if (!eat('}')) ok = false;
        } else if (t[i] == '[') {
            ++i;
            v.type = Json::Array;
            if (eat(']')) return v;
            do v.a.push_back(value());
            while (ok && eat(','));
            if (!eat(']')) ok = false;
        } else if (t[i] == '"') {
            v.type = Json::String;
            v.s = str();
        } else if (t.compare(i, 4, "true") == 0 || t.compare(i, 5, "false") == 0) {
            v.type = Json::Bool;
            v.b = t[i] == 't';
            i += v.b ? 4 : 5;
        } else if (t.compare(i, 4, "null") == 0) {
            i += 4;
        } else {
            v.type = Json::Number;
            std::size_t used = 0;
            v.n = std::stod(t.substr(i, 32), &used);
            i += used;
        }
        return v;
    }
};

Json manifest() {
    std::string text = test::readText(test::sourcePath("conformance/manifest.json"));
    Parser p{text};
    Json j = p.value();
    EXPECT_TRUE(p.ok) << "conformance/manifest.json is not valid JSON";
    return j;
}

}  // namespace

TEST(ConformanceCoverage, EveryCodeHasAnInvalidFileOrAnExemption) {
    Json m = manifest();
    std::set<std::string> covered;
    for (const Json& f : m["files"].a) {
        for (const Json& set : f["expect"]["should"]["codeSets"].a)
            for (const Json& c : set.a) covered.insert(c.s);
        if (f["file"].s.rfind("invalid/", 0) != 0) continue;
        // Each of our invalid files sits in the folder of the code it is for.
        std::string dir = f["file"].s.substr(8, f["file"].s.find('/', 8) - 8);
        EXPECT_EQ(dir, f["covers"].s) << f["file"].s;
    }
    for (const CodeInfo& c : allCodes()) {
        bool exempt = m["noFile"].o.count(c.name) > 0;
        EXPECT_TRUE(covered.count(c.name) || exempt)
            << c.name << " has no conformance/invalid file and no noFile entry in the manifest";
        EXPECT_FALSE(covered.count(c.name) && exempt) << c.name << " has a file and an exemption";
    }
    for (const auto& [name, why] : m["noFile"].o) {
        EXPECT_TRUE(findCode(name).has_value()) << "noFile names an unknown code " << name;
        EXPECT_FALSE(why.s.empty()) << name;
    }
}

TEST(ConformanceCoverage, EveryFileReportsExactlyTheExpectedCodesAndCells) {
    Json m = manifest();
    ASSERT_GT(m["files"].a.size(), 50u);
    for (const Json& f : m["files"].a) {
        std::string path = test::sourcePath("conformance/" + f["file"].s);
        ReadOptions options;
        for (const auto& [name, value] : f["limits"].o) {
            auto n = static_cast<std::uint64_t>(value.n);
            if (name == "bytes") options.limits.maxBytes = n;
            else if (name == "layers") options.limits.maxLayers = static_cast<std::uint32_t>(n);
            else if (name == "cells") options.limits.maxCells = n;
            else if (name == "samples") options.limits.maxSamplesPerCurve = n;
            else if (name == "cycle-length") options.limits.maxListLength = n;
            else if (name == "nodes") options.limits.maxNodesPerCycle = n;
            else if (name == "depth") options.limits.maxDepth = static_cast<std::uint32_t>(n);
            else if (name == "string") options.limits.maxStringBytes = n;
            else ADD_FAILURE() << f["file"].s << ": unknown limit " << name;
        }
        const Json& should = f["expect"]["should"];
        Diagnostics diags;
        ReadResult r = readDocumentFile(path, options, diags);
        if (r.ok()) validate(r.document, ValidateOptions{}, diags, &r.sourceMap);
        std::set<std::string> codes, optional;
        std::set<Id> cells, wantCells;
        for (const Json& c : should["optional"].a) optional.insert(c.s);
        for (const Diagnostic& d : diags.items()) {
            if (optional.count(codeInfo(d.code).name)) continue;
            codes.insert(codeInfo(d.code).name);
            if (!d.cells.empty()) cells.insert(d.cells.front());
        }
        bool oneOfTheSets = false;
        for (const Json& set : should["codeSets"].a) {
            std::set<std::string> want;
            for (const Json& c : set.a) want.insert(c.s);
            oneOfTheSets = oneOfTheSets || want == codes;
        }
        EXPECT_TRUE(oneOfTheSets) << f["file"].s << "\n" << test::dump(diags);
        for (const Json& c : should["cells"].a) wantCells.insert(static_cast<Id>(c.n));
        if (should["cells"].type == Json::Array)
            EXPECT_EQ(cells, wantCells) << f["file"].s << "\n" << test::dump(diags);
        EXPECT_EQ(diags.hasErrors(), !f["expect"]["must"]["valid"].b) << f["file"].s << "\n" << test::dump(diags);
    }
}
