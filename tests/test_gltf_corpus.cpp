// The malformed glTF corpus (tests/gltf_corpus, written by make_corpus.py):
// every file either fails with ONE line that names the file once and says
// what is wrong, or (where rendering can go on) loads with a warning saying
// so. Never a crash, a hang, or a silent success.
#include <gtest/gtest.h>
#include <fstream>
#include <sstream>
#include "scenes_test_support.h"

using namespace pl;

namespace {

struct Case {
    std::string file, kind, text;
};

std::vector<Case> cases() {
    std::vector<Case> out;
    std::ifstream f(test::sourceDir() + "/tests/gltf_corpus/expected.txt");
    std::string line;
    while (std::getline(f, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::stringstream ss(line);
        Case c;
        std::getline(ss, c.file, '\t');
        std::getline(ss, c.kind, '\t');
        std::getline(ss, c.text);
        out.push_back(c);
    }
    return out;
}

size_t occurrences(const std::string& s, const std::string& part) {
    size_t n = 0;
    for (size_t p = s.find(part); p != std::string::npos; p = s.find(part, p + 1)) ++n;
    return n;
}

TEST(GltfCorpus, HasAtLeastTwentyMalformedFiles) { EXPECT_GE(cases().size(), 20u); }

TEST(GltfCorpus, EveryFileGivesItsExpectedErrorOrWarning) {
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.file);
        const std::string path = test::sourceDir() + "/tests/gltf_corpus/" + c.file;
        std::vector<std::string> warnings;
        scenes::LoadOptions o;
        o.width = 16;
        o.height = 16;
        o.warnings = &warnings;
        try {
            Scene sc = scenes::loadScene(path, o);
            EXPECT_EQ(c.kind, "warning") << "loaded, but should fail with: " << c.text;
            bool found = false;
            for (const std::string& w : warnings) {
                found = found || w.find(c.text) != std::string::npos;
                EXPECT_EQ(w.find('\n'), std::string::npos) << w;
                EXPECT_EQ(w.rfind(path + ": ", 0), 0u) << "a warning must start with the file: " << w;
            }
            EXPECT_TRUE(found) << "no warning contains '" << c.text << "'";
            std::printf("  %-30s warning: %s\n", c.file.c_str(), warnings.empty() ? "" : warnings.back().c_str());
        } catch (const std::runtime_error& e) {
            const std::string msg = e.what();
            std::printf("  %-30s error:   %s\n", c.file.c_str(), msg.substr(msg.find(c.file)).c_str());
            EXPECT_EQ(c.kind, "error") << "failed, but should load with a warning: " << msg;
            EXPECT_EQ(msg.find('\n'), std::string::npos) << "not one line: " << msg;
            EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << "must start with 'FILE: ': " << msg;
            EXPECT_EQ(occurrences(msg, c.file), 1u) << "the file must be named once: " << msg;
            EXPECT_NE(msg.find(c.text), std::string::npos) << "expected '" << c.text << "' in: " << msg;
            EXPECT_GT(msg.size(), path.size() + 8) << "says nothing about the problem: " << msg;
        }
    }
}

}  // namespace
