// `pathlab tour --export DIR` writes what it says: a PNG per step that decodes
// and is not blank, and a handout (index.html, index.md) that references every
// image with the step's title, caption, question and answer. `--check` exits 1
// when a claim fails, and a broken tour file is one line with exit code 2.
#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>
#include <gtest/gtest.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

const std::string kPathlab = std::string(PATHLAB_BINARY_DIR) + "/pathlab";

int runPathlab(const std::string& args, const fs::path& log) {
    const int rc = std::system((kPathlab + " " + args + " > " + log.string() + " 2>&1").c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string read(const fs::path& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

fs::path writeTour(const fs::path& dir, const std::string& claimBound) {
    fs::create_directories(dir);
    const fs::path p = dir / "small.json";
    std::ofstream(p)
        << R"({"title": "Small <tour>", "description": "For the test.", "check": {"size": [24, 24], "spp": 4},
      "steps": [
        {"title": "Render", "caption": "line one\nline two", "state": {"scene": "cornell", "render": {"maxLength": 3}},
         "panels": ["render", "grid"], "focus": ["render"], "question": "Why?", "answer": "Because.",
         "claims": [{"kind": "regionMean", "text": "the box is lit", "above": )" +
               claimBound + R"(}]},
        {"title": "Grid", "caption": "the techniques", "focus": ["grid"], "state": {"grid": {"image": "unweighted"}}},
        {"title": "Error", "caption": "PT against LT", "state": {"scene": "point-over-plane", "render": {"algorithm": "pt", "maxLength": 2}},
         "panels": ["render", "error"], "focus": ["error"],
         "claims": [{"kind": "lowerError", "a": {"label": "pt", "spp": 4}, "b": {"label": "lt", "state": {"render": {"algorithm": "lt"}}, "spp": 4},
                     "reference": "analytic", "region": [0, 0, 1, 0.45]}]}
      ]})";
    return p;
}

}  // namespace

TEST(TourExport, WritesAPngPerStepAndTheHandout) {
    const fs::path dir = fs::temp_directory_path() / "pathlab-tour-export";
    fs::remove_all(dir);
    const fs::path tour = writeTour(dir, "0.01");
    const fs::path out = dir / "handout";
    ASSERT_EQ(
        runPathlab("tour --export " + out.string() + " --tour " + tour.string() + " --size 32x32 --spp 2 --threads 2",
                   dir / "export.log"),
        0)
        << read(dir / "export.log");
    const std::string html = read(out / "index.html"), md = read(out / "index.md");
    std::set<size_t> hashes;
    for (const char* png : {"step-01.png", "step-02.png", "step-03.png"}) {
        int w = 0, h = 0, n = 0;
        unsigned char* px = stbi_load((out / png).string().c_str(), &w, &h, &n, 3);
        ASSERT_NE(px, nullptr) << png;
        EXPECT_GT(w, 16);
        EXPECT_GT(h, 16);
        std::set<int> values(px, px + size_t(w) * h * 3);  // not blank: many distinct values
        EXPECT_GT(values.size(), 8u) << png;
        hashes.insert(std::hash<std::string>{}(std::string((char*)px, size_t(w) * h * 3)));
        stbi_image_free(px);
        EXPECT_NE(html.find(std::string("src=\"") + png + "\""), std::string::npos) << png;
        EXPECT_NE(md.find(std::string("(") + png + ")"), std::string::npos) << png;
    }
    EXPECT_EQ(hashes.size(), 3u);  // the render, the grid and the error plot differ
    for (const char* text : {"Render", "Grid", "Error", "Why?", "Because.", "the box is lit", "PT against LT"}) {
        EXPECT_NE(html.find(text), std::string::npos) << text;
        EXPECT_NE(md.find(text), std::string::npos) << text;
    }
    EXPECT_NE(html.find("Small &lt;tour&gt;"), std::string::npos);  // escaped
    EXPECT_NE(html.find("line one<br>"), std::string::npos);
    const std::string log = read(dir / "export.log");
    EXPECT_NE(log.find("step 3 'Error'"), std::string::npos) << log;
}

TEST(TourExport, CheckExitsOneWhenAClaimFails) {
    const fs::path dir = fs::temp_directory_path() / "pathlab-tour-check";
    fs::remove_all(dir);
    EXPECT_EQ(runPathlab("tour --check --threads 2 --tour " + writeTour(dir / "true", "0.01").string(), dir / "ok.log"),
              0)
        << read(dir / "ok.log");
    const std::string ok = read(dir / "ok.log");
    EXPECT_NE(ok.find("the box is lit | measured"), std::string::npos) << ok;
    EXPECT_NE(ok.find("2 claims, 2 passed, 0 failed"), std::string::npos) << ok;
    // The same claim with an impossible bound: it fails, and so does the command.
    EXPECT_EQ(
        runPathlab("tour --check --threads 2 --tour " + writeTour(dir / "false", "1e9").string(), dir / "bad.log"), 1);
    const std::string bad = read(dir / "bad.log");
    EXPECT_NE(bad.find("bound > 1e+09 | FAIL"), std::string::npos) << bad;
    EXPECT_NE(bad.find("1 failed"), std::string::npos) << bad;
}

TEST(TourExport, BrokenTourIsOneLineWithExitCodeTwo) {
    const fs::path dir = fs::temp_directory_path() / "pathlab-tour-broken";
    fs::create_directories(dir);
    std::ofstream(dir / "broken.json")
        << R"({"title": "B", "steps": [{"title": "One", "state": {"render": {"heuristic": 3}}}]})";
    EXPECT_EQ(runPathlab("tour --check --tour " + (dir / "broken.json").string(), dir / "log"), 2);
    EXPECT_EQ(read(dir / "log"), "pathlab: " + (dir / "broken.json").string() +
                                     ": step 1 'One': 'state.render.heuristic': expected a string\n");
    EXPECT_EQ(runPathlab("tour --check --tour nonexistent-tour", dir / "log2"), 2);
    EXPECT_NE(read(dir / "log2").find("unknown tour 'nonexistent-tour'"), std::string::npos);
    EXPECT_EQ(runPathlab("tour", dir / "log3"), 2);
    EXPECT_EQ(read(dir / "log3"), "pathlab: tour: give one of --list, --check, --export DIR\n");
}
