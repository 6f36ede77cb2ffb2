#include "tour_state.h"
#include "json_fields.h"
#include "parse_values.h"
#include "renderer/technique.h"

namespace pl::app {

namespace {
const std::map<std::string, Algorithm> kAlgorithmNames = algorithmNames();
const std::map<std::string, MisHeuristic> kHeuristics{
    {"balance", MisHeuristic::Balance}, {"power", MisHeuristic::Power}, {"uniform", MisHeuristic::Uniform}};
const std::map<std::string, int> kGridImages{{"weighted", 0}, {"unweighted", 1}, {"weight", 2}};
const std::map<std::string, int> kDisplayModes{{"srgb", 0}, {"gamma2.2", 1}, {"linear", 2}, {"false-colour", 3}};

void readRender(const JsonFields& top, StepSetup& s) {
    JsonFields r = top.object("render");
    RenderSettings& st = s.settings;
    st.algorithm = r.lookup("algorithm", kAlgorithmNames, st.algorithm);
    st.heuristic = r.lookup("heuristic", kHeuristics, st.heuristic);
    st.maxLength = r.integer("maxLength", st.maxLength, 1, 64);
    st.russianRoulette = r.boolean("russianRoulette", st.russianRoulette);
    st.seed = uint64_t(r.number("seed", double(st.seed), 0, 9007199254740992.0));
    st.techniques = r.string("techniques", st.techniques);
    st.explicitMis = r.boolean("explicitMis", st.explicitMis);
    st.mergeRadius = r.number("mergeRadius", st.mergeRadius, 0, 1e30);
    st.mergeAlpha = r.number("mergeAlpha", st.mergeAlpha, 0.01, 1);
    try {
        (void)TechniqueMask::parse(st.techniques, st.maxLength);
    } catch (const std::exception& e) {
        r.fail("techniques", e.what());
    }
    s.targetSpp = r.integer("targetSpp", 0, 0, 1 << 30);
    s.targetSeconds = r.number("targetSeconds", 0, 0, 1e7);
}
}  // namespace

StepSetup stepSetup(const nlohmann::json& state) {
    if (!state.is_object()) throw std::runtime_error("expected a JSON object");
    StepSetup s;
    JsonFields top(state, "");
    s.scene = top.string("scene", s.scene);
    if (s.scene.empty()) top.fail("scene", "empty");
    s.camera = top.string("camera", "");
    s.reference = top.string("reference", "");
    if (top.has("size")) {
        auto wh = top.intPair("size", 1, 16384, "[width, height] with 1..16384");
        s.width = wh[0];
        s.height = wh[1];
    }
    readRender(top, s);
    JsonFields d = top.object("display");
    s.exposure = float(d.number("exposure", 0, -40, 40));
    if (d.has("mode")) {
        (void)d.lookup("mode", kDisplayModes, 0);
        s.displayMode = d.string("mode", "");
    }
    JsonFields g = top.object("grid");
    if (g.has("image")) {
        (void)g.lookup("image", kGridImages, 0);
        s.gridImage = g.string("image", "");
    }
    if (g.has("large")) s.largeCell = g.intPair("large", 0, 1 << 20, "[s, t]");
    JsonFields in = top.object("inspector");
    s.sample = uint64_t(in.number("sample", 0, 0, 9007199254740992.0));
    s.step = in.integer("step", -1, -1, 1 << 20);
    if (in.has("pixel")) s.pixel = in.intPair("pixel", 0, 16383, "[x, y]");
    return s;
}

}  // namespace pl::app
