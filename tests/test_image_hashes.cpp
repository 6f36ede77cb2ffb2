// What a restructuring of the renderer must not change: for a fixed list of
// configurations (every classroom scene x PT / LT / BPT x balance / power /
// uniform, technique masks, Russian roulette, explicit MIS, connection
// roulette, a thin lens; 2 spp
// at 96x96, seed 5), a hash of the float image, of every technique image, and
// of the path records of a few samples, compared with tests/data/image_hashes*.txt.
// The same bits, not "within tolerance". After a change that is meant to alter
// the numbers, re-record with PATHLAB_RECORD_HASHES=1, remove the other
// machines' recordings (they are stale then) and say why in the commit.
#include <gtest/gtest.h>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include "renderer/progressive_renderer.h"
#include "scenes/scene_library.h"

namespace pl {
namespace {

// FNV-1a over raw bytes.
struct Hash {
    uint64_t h = 1469598103934665603ull;
    void bytes(const void* p, size_t n) {
        for (size_t i = 0; i < n; ++i) h = (h ^ static_cast<const unsigned char*>(p)[i]) * 1099511628211ull;
    }
    template <class T>
    void value(const T& v) {
        bytes(&v, sizeof v);
    }
    void floats(const std::vector<float>& v) { bytes(v.data(), v.size() * sizeof(float)); }
    void doubles(const std::vector<double>& v) { bytes(v.data(), v.size() * sizeof(double)); }
    void text(const std::string& s) { bytes(s.data(), s.size()); }
};

std::string hex(uint64_t h) {
    std::ostringstream o;
    o << std::hex << h;
    return o.str();
}

struct Config {
    std::string scene;
    RenderSettings settings;
    std::string label() const {
        std::ostringstream o;
        o << scene << " " << algorithmName(settings.algorithm) << ":" << heuristicName(settings.heuristic)
          << " mask=" << settings.techniques << (settings.russianRoulette ? " rr" : "")
          << (settings.explicitMis ? " explicit" : "")
          << (settings.connectionRoulette > 0.0 ? " connection-rr=" + std::to_string(settings.connectionRoulette) : "");
        return o.str();
    }
};

std::vector<Config> configurations() {
    std::vector<Config> out;
    auto add = [&](const std::string& scene, Algorithm a, MisHeuristic h, const std::string& mask = "all",
                   bool rr = false, bool explicitMis = false, double connectionRoulette = 0.0) {
        Config c{scene, {}};
        c.settings.algorithm = a;
        c.settings.heuristic = h;
        c.settings.maxLength = 8;
        c.settings.seed = 5;
        c.settings.techniques = mask;
        c.settings.russianRoulette = rr;
        c.settings.explicitMis = explicitMis;
        c.settings.connectionRoulette = connectionRoulette;
        out.push_back(c);
    };
    std::vector<std::string> scenes;
    for (const auto& e : scenes::builtinScenes()) scenes.push_back(e.name);
    scenes.push_back("furnace:lens=0.1");
    for (const std::string& s : scenes)
        for (Algorithm a : {Algorithm::PT, Algorithm::LT, Algorithm::BPT})
            for (MisHeuristic h : {MisHeuristic::Balance, MisHeuristic::Power, MisHeuristic::Uniform}) add(s, a, h);
    for (const std::string s : {"cornell-smallvcm", "veach-bidir", "furnace:lens=0.1"}) {
        for (const std::string mask : {"s0,s1", "all,-s0t3", "k2", "-t1", "s2"})
            add(s, Algorithm::BPT, MisHeuristic::Power, mask);
        for (Algorithm a : {Algorithm::PT, Algorithm::LT, Algorithm::BPT}) add(s, a, MisHeuristic::Power, "all", true);
        add(s, Algorithm::BPT, MisHeuristic::Balance, "all", false, true);
        add(s, Algorithm::BPT, MisHeuristic::Power, "all,-s1t2", true);
        for (Algorithm a : {Algorithm::PT, Algorithm::BPT}) add(s, a, MisHeuristic::Power, "all", true, false, 0.3);
    }
    return out;
}

std::string imageHashes(const Config& c) {
    Scene scene = scenes::loadScene(c.scene, 96, 96);
    ProgressiveRenderer r(scene, c.settings, true, 2);
    for (int i = 0; i < 2; ++i) r.renderIteration();
    Hash image, techniques;
    image.floats(r.film().image().rgb);
    for (int slot = 0; slot < r.integrator().plan().slotCount(); ++slot)
        for (auto kind :
             {Film::TechniqueImage::Weighted, Film::TechniqueImage::Unweighted, Film::TechniqueImage::Weight})
            techniques.floats(r.film().techniqueImage(slot, kind).rgb);
    return hex(image.h) + " " + hex(techniques.h);
}

void hashVertex(Hash& h, const VertexRecord& v) {
    h.text(v.name);
    h.text(v.kind);
    for (const Vec3& x : {v.p, v.n, v.ns, v.throughput}) h.value(x);
    h.value(v.material);
    h.value(v.light);
    h.value(v.delta);
    h.value(v.infinite);
    h.value(v.pdfFwd);
    h.value(v.pdfRev);
}

void hashTechnique(Hash& h, const TechniqueRecord& t) {
    h.value(t.st.s);
    h.value(t.st.t);
    h.value(t.evaluated);
    h.value(t.visible);
    for (const Vec3& x : {t.from, t.to, t.fsLight, t.fsEye, t.unweighted, t.weighted}) h.value(x);
    h.value(t.hasSegment);
    h.value(t.hasSampledLight);
    if (t.hasSampledLight) hashVertex(h, t.sampledLight);
    h.value(t.G);
    for (double w : {t.weight, t.weightRecursive, t.weightExplicit}) h.value(w);
    h.doubles(t.pdfs);
    h.doubles(t.pL);
    h.doubles(t.pE);
    h.value(t.pixelX);
    h.value(t.pixelY);
    for (const FactorRecord& f : t.factors) {
        h.text(f.name);
        h.value(f.value);
    }
    h.text(t.pathClass);
}

std::string recordHash(const std::string& sceneName, Algorithm a) {
    Scene scene = scenes::loadScene(sceneName, 96, 96);
    RenderSettings st;
    st.algorithm = a;
    st.maxLength = 8;
    st.seed = 5;
    BidirectionalIntegrator integ(scene, st);
    struct Null : ContributionSink {
        void add(const Contribution&) override {}
    } sink;
    BidirectionalIntegrator::Scratch sc;
    Hash h;
    for (auto [x, y] : {std::pair{10, 20}, {48, 48}, {80, 70}, {30, 60}})
        for (uint64_t sample : {0u, 1u, 7u}) {
            PathRecord rec;
            integ.sample(x, y, sample, sink, sc, &rec);
            for (const VertexRecord& v : rec.light) hashVertex(h, v);
            for (const VertexRecord& v : rec.eye) hashVertex(h, v);
            for (const TechniqueRecord& t : rec.techniques) hashTechnique(h, t);
            h.value(rec.pixelSum);
        }
    return hex(h.h);
}

std::map<std::string, std::string> computeAll() {
    std::map<std::string, std::string> out;
    for (const Config& c : configurations()) out["image " + c.label()] = imageHashes(c);
    for (const std::string s :
         {"cornell-smallvcm", "caustic", "furnace:lens=0.1", "veach-mis", "cornell-smallvcm-3", "sds"})
        for (Algorithm a : {Algorithm::PT, Algorithm::LT, Algorithm::BPT})
            out[std::string("record ") + s + " " + algorithmName(a)] = recordHash(s, a);
    return out;
}

// Recordings: image_hashes.txt, and the same code recorded where the floating
// point differs in the last bits (another CPU, another libm, Embree's AVX-512
// kernels with PATHLAB_EMBREE_CONFIG=""): image_hashes-NAME.txt. The bits must
// equal one recording in full.
const std::string kDir = std::string(PATHLAB_SOURCE_DIR) + "/tests/data";

std::map<std::string, std::string> readRecording(const std::filesystem::path& file) {
    std::ifstream f(file);
    std::map<std::string, std::string> recorded;
    for (std::string line; std::getline(f, line);)
        if (auto eq = line.rfind(" = "); eq != std::string::npos) recorded[line.substr(0, eq)] = line.substr(eq + 3);
    return recorded;
}

// The labels whose hashes differ from the recording (or are missing from it).
std::vector<std::string> differences(const std::map<std::string, std::string>& now,
                                     const std::map<std::string, std::string>& recorded) {
    std::vector<std::string> out;
    for (const auto& [label, h] : now)
        if (auto it = recorded.find(label); it == recorded.end() || it->second != h) out.push_back(label);
    if (recorded.size() != now.size()) out.push_back("(the list of configurations changed)");
    return out;
}

TEST(ImageHashes, SameBitsAsRecorded) {
    const auto now = computeAll();
    if (const char* name = std::getenv("PATHLAB_RECORD_HASHES")) {
        // PATHLAB_RECORD_HASHES=1: image_hashes.txt; =NAME: image_hashes-NAME.txt.
        const std::string file =
            kDir + (std::string(name) == "1" ? "/image_hashes.txt" : "/image_hashes-" + std::string(name) + ".txt");
        std::ofstream f(file);
        for (const auto& [label, h] : now) f << label << " = " << h << "\n";
        GTEST_SKIP() << "recorded " << now.size() << " hashes in " << file;
    }
    std::string closest;
    std::vector<std::string> fewest;
    for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("image_hashes", 0) != 0 || entry.path().extension() != ".txt") continue;
        const std::vector<std::string> d = differences(now, readRecording(entry.path()));
        if (d.empty()) return;  // the same bits as this recording
        if (closest.empty() || d.size() < fewest.size()) closest = name, fewest = d;
    }
    ASSERT_FALSE(closest.empty()) << kDir << ": no image_hashes*.txt (record with PATHLAB_RECORD_HASHES=1)";
    for (size_t i = 0; i < fewest.size() && i < 20; ++i) ADD_FAILURE() << "different bits: " << fewest[i];
    FAIL() << fewest.size() << " configurations differ from the closest recording, " << closest;
}

}  // namespace
}  // namespace pl
