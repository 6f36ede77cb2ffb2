// Tour files: every field read, written back and read again; inheritance of
// states and panels; every error message names the step and the field.
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include "app/tour_json.h"
#include "app/tour_state.h"

using namespace pl;
using namespace pl::app;
using nlohmann::json;

namespace {

json fullTour() {
    return json::parse(R"({
      "version": 1, "title": "T", "description": ["line 1", "line 2"],
      "check": {"size": [32, 24], "spp": 8},
      "steps": [
        {"title": "one", "caption": "c1", "state": {"scene": "furnace", "render": {"algorithm": "pt", "maxLength": 4}},
         "panels": ["render", "grid"], "focus": ["grid"],
         "actions": [{"afterSpp": 16, "state": {"render": {"algorithm": "bpt"}}}, {"afterSeconds": 2.5, "inspectorSteps": 1}],
         "question": "q?", "answer": "a.",
         "claims": [
           {"kind": "regionMean", "text": "dark", "region": [0.1, 0.2, 0.3, 0.4], "below": 0.5},
           {"kind": "regionMean", "image": {"technique": [1, 2], "kind": "weight"}, "above": 0.25},
           {"kind": "contributes", "technique": [0, 3], "expect": false},
           {"kind": "contributes", "technique": [1, 1], "expect": true, "above": 0.01},
           {"kind": "weightedSum", "below": 1e-5},
           {"kind": "coverage", "length": 2, "expect": true},
           {"kind": "coverage", "pathClass": "L S D S E", "expect": false},
           {"kind": "lowerError", "a": {"label": "BPT", "state": {"render": {"algorithm": "bpt"}}, "spp": 25},
            "b": {"label": "PT", "spp": 56}, "reference": "converged", "referenceSpp": 512,
            "region": [0, 0, 0.5, 0.5], "below": 0.8}],
         "check": {"size": [16, 16], "spp": 2}},
        {"title": "two", "caption": ["a", "b"], "state": {"render": {"heuristic": "balance"}, "inspector": {"pixel": [3, 4]}}},
        {"title": "three", "inherit": false, "state": {"scene": "cornell"}, "panels": ["scene"], "focus": ["scene"]}
      ]})");
}

std::string errorOf(const json& j) {
    try {
        tourFromJson(j);
    } catch (const std::exception& e) {
        return e.what();
    }
    return "no error";
}

// The full tour with step 1 (index 0) patched.
json withStep0(const json& patch) {
    json j = fullTour();
    j["steps"][0].merge_patch(patch);
    return j;
}

}  // namespace

TEST(TourJson, ReadsEveryField) {
    Tour t = tourFromJson(fullTour());
    EXPECT_EQ(t.title, "T");
    EXPECT_EQ(t.description, "line 1\nline 2");
    EXPECT_EQ(t.check.width, 32);
    EXPECT_EQ(t.check.height, 24);
    EXPECT_EQ(t.check.spp, 8);
    ASSERT_EQ(t.steps.size(), 3u);
    const TourStep& s = t.steps[0];
    EXPECT_EQ(s.title, "one");
    EXPECT_EQ(s.caption, "c1");
    EXPECT_EQ(s.state["scene"], "furnace");
    EXPECT_EQ(*s.panels, (std::vector<std::string>{"render", "grid"}));
    EXPECT_EQ(*s.focus, (std::vector<std::string>{"grid"}));
    ASSERT_EQ(s.actions.size(), 2u);
    EXPECT_EQ(s.actions[0].afterSpp, 16);
    EXPECT_EQ(s.actions[0].state["render"]["algorithm"], "bpt");
    EXPECT_EQ(s.actions[1].afterSeconds, 2.5);
    EXPECT_EQ(s.actions[1].inspectorSteps, 1);
    EXPECT_EQ(s.question, "q?");
    EXPECT_EQ(s.answer, "a.");
    ASSERT_EQ(s.claims.size(), 8u);
    EXPECT_EQ(s.claims[0].text, "dark");
    EXPECT_EQ(s.claims[0].region.x0, 0.1);
    EXPECT_EQ(s.claims[0].region.y1, 0.4);
    EXPECT_EQ(*s.claims[0].below, 0.5);
    EXPECT_FALSE(s.claims[0].image.technique);
    EXPECT_EQ(s.claims[1].image.technique->first, 1);
    EXPECT_EQ(s.claims[1].image.technique->second, 2);
    EXPECT_EQ(s.claims[1].image.kind, "weight");
    EXPECT_EQ(*s.claims[1].above, 0.25);
    EXPECT_EQ(s.claims[2].technique, std::make_pair(0, 3));
    EXPECT_FALSE(s.claims[2].expect);
    EXPECT_TRUE(s.claims[3].expect);
    EXPECT_EQ(*s.claims[3].above, 0.01);
    EXPECT_EQ(*s.claims[4].below, 1e-5);
    EXPECT_EQ(s.claims[5].length, 2);
    EXPECT_EQ(s.claims[6].pathClass, "L S D S E");
    const Claim& e = s.claims[7];
    EXPECT_EQ(e.a.label, "BPT");
    EXPECT_EQ(e.a.spp, 25);
    EXPECT_EQ(e.a.state["render"]["algorithm"], "bpt");
    EXPECT_EQ(e.b.label, "PT");
    EXPECT_EQ(e.b.spp, 56);
    EXPECT_EQ(e.reference, "converged");
    EXPECT_EQ(e.referenceSpp, 512);
    EXPECT_EQ(e.region.x1, 0.5);
    EXPECT_EQ(*e.below, 0.8);
    EXPECT_EQ(s.check->width, 16);
    EXPECT_EQ(s.check->spp, 2);
    EXPECT_EQ(t.steps[1].caption, "a\nb");
    EXPECT_FALSE(t.steps[2].inherit);
}

TEST(TourJson, DefaultsOfAMinimalTour) {
    Tour t = tourFromJson(json::parse(R"({"title": "M", "steps": [{"title": "s"}]})"));
    EXPECT_EQ(t.check.width, 64);
    EXPECT_EQ(t.check.spp, 16);
    EXPECT_EQ(resolvedPanels(t, 0), (std::vector<std::string>{"render", "controls", "grid", "inspector"}));
    EXPECT_EQ(resolvedFocus(t, 0), (std::vector<std::string>{"render"}));
    EXPECT_EQ(stepSetup(resolvedState(t, 0)).scene, "cornell-smallvcm");
}

TEST(TourJson, StepsInheritStatePanelsAndFocus) {
    Tour t = tourFromJson(fullTour());
    StepSetup s1 = stepSetup(resolvedState(t, 1));
    EXPECT_EQ(s1.scene, "furnace");                           // from step 1
    EXPECT_EQ(s1.settings.algorithm, Algorithm::PT);          // from step 1
    EXPECT_EQ(s1.settings.maxLength, 4);                      // from step 1
    EXPECT_EQ(s1.settings.heuristic, MisHeuristic::Balance);  // its own
    ASSERT_TRUE(s1.pixel);
    EXPECT_EQ((*s1.pixel)[1], 4);
    EXPECT_EQ(resolvedPanels(t, 1), (std::vector<std::string>{"render", "grid"}));
    EXPECT_EQ(resolvedFocus(t, 1), (std::vector<std::string>{"grid"}));
    EXPECT_EQ(checkSettings(t, 0).width, 16);
    EXPECT_EQ(checkSettings(t, 1).width, 32);
    // inherit = false: the default state with its own patch only.
    StepSetup s2 = stepSetup(resolvedState(t, 2));
    EXPECT_EQ(s2.scene, "cornell");
    EXPECT_EQ(s2.settings.algorithm, Algorithm::BPT);
    EXPECT_FALSE(s2.pixel);
    EXPECT_EQ(resolvedState(t, 2), json::parse(R"({"scene": "cornell"})"));
}

TEST(TourJson, WritesWhatItReads) {
    Tour t = tourFromJson(fullTour());
    json written = tourToJson(t);
    Tour back = tourFromJson(written);
    EXPECT_EQ(tourToJson(back), written);
    EXPECT_EQ(back.steps[0].claims[7].b.spp, 56);
    EXPECT_EQ(back.steps[1].caption, "a\nb");
    const auto dir = std::filesystem::temp_directory_path() / "pathlab-tour-json";
    std::filesystem::create_directories(dir);
    saveTour((dir / "t.json").string(), t);
    Tour file = loadTour((dir / "t.json").string());
    EXPECT_EQ(file.source, (dir / "t.json").string());
    EXPECT_EQ(tourToJson(file), written);
}

TEST(TourJson, StatePatchTurnsOneStateIntoTheOther) {
    json a = json::parse(
        R"({"scene": "cornell", "render": {"algorithm": "pt", "seed": 3}, "inspector": {"pixel": [1, 2]}})");
    json b =
        json::parse(R"({"scene": "cornell", "render": {"algorithm": "bpt", "seed": 3}, "grid": {"image": "weight"}})");
    json p = statePatch(a, b);
    EXPECT_EQ(p, json::parse(R"({"render": {"algorithm": "bpt"}, "inspector": null, "grid": {"image": "weight"}})"));
    json c = a;
    c.merge_patch(p);
    EXPECT_EQ(c, b);
}

TEST(TourJson, ErrorsNameTheStepAndTheField) {
    struct Case {
        json j;
        std::string expected;
    };
    const std::vector<Case> cases{
        {json::array(), "expected a JSON object"},
        {json::parse(R"({"steps": [{"title": "s"}]})"), "'title': missing"},
        {json::parse(R"({"title": "T"})"), "'steps': expected a non-empty array of steps"},
        {json::parse(R"({"title": "T", "steps": []})"), "'steps': expected a non-empty array of steps"},
        {json::parse(R"({"title": "T", "version": 2, "steps": [{"title": "s"}]})"), "'version': out of range [1, 1]"},
        {json::parse(R"({"title": "T", "stepz": 1, "steps": [{"title": "s"}]})"), "'stepz': unknown field"},
        {json::parse(R"({"title": "T", "check": {"spp": 0}, "steps": [{"title": "s"}]})"),
         "'check.spp': out of range [1, 1.04858e+06]"},
        {json::parse(R"({"title": "T", "steps": [3]})"), "step 1: expected an object"},
        {json::parse(R"({"title": "T", "steps": [{"caption": "x"}]})"), "step 1: 'title': missing"},
        {withStep0({{"colour", 1}}), "step 1 'one': 'colour': unknown field"},
        {withStep0({{"caption", 5}}), "step 1 'one': 'caption': expected a string or an array of lines"},
        {withStep0({{"caption", {"a", 1}}}), "step 1 'one': 'caption[1]': expected a string"},
        {withStep0({{"state", 1}}), "step 1 'one': 'state': expected an object (a partial state)"},
        {withStep0({{"inherit", "no"}}), "step 1 'one': 'inherit': expected true or false"},
        {withStep0({{"state", {{"render", {{"algorithm", "mlt"}}}}}}),
         "step 1 'one': 'state.render.algorithm': unknown value 'mlt' (use bpm, bpt, lt, ppm, pt, vcm)"},
        {withStep0({{"state", {{"render", {{"maxLength", 0}}}}}}),
         "step 1 'one': 'state.render.maxLength': out of range [1, 64]"},
        {withStep0({{"state", {{"scene", ""}}}}), "step 1 'one': 'state.scene': empty"},
        {withStep0({{"state", {{"size", {0, 3}}}}}),
         "step 1 'one': 'state.size': expected [width, height] with 1..16384"},
        {withStep0({{"state", {{"grid", {{"image", "x"}}}}}}),
         "step 1 'one': 'state.grid.image': unknown value 'x' (use unweighted, weight, weighted)"},
        {withStep0({{"state", {{"display", {{"mode", "hdr"}}}}}}),
         "step 1 'one': 'state.display.mode': unknown value 'hdr' (use false-colour, gamma2.2, linear, srgb)"},
        {withStep0({{"state", {{"inspector", {{"pixel", {1}}}}}}}),
         "step 1 'one': 'state.inspector.pixel': expected [x, y]"},
        {withStep0({{"state", {{"render", {{"techniques", "q7"}}}}}}), "step 1 'one': 'state.render.techniques': "},
        {withStep0({{"panels", "render"}}), "step 1 'one': 'panels': expected an array of panel names"},
        {withStep0({{"panels", {"render", "plot"}}}),
         "step 1 'one': 'panels[1]': unknown panel 'plot' (use render, controls, scene, grid, inspector, error)"},
        {withStep0({{"focus", {"scene"}}}), "step 1 'one': 'focus': panel 'scene' is not among the visible panels"},
        {withStep0({{"actions", {1}}}), "step 1 'one': 'actions[0]': expected an object"},
        {withStep0({{"actions", {{{"state", {{"seed", 1}}}}}}}),
         "step 1 'one': 'actions[0].afterSpp': give either afterSpp or afterSeconds"},
        {withStep0({{"actions", {{{"afterSpp", 4}}}}}),
         "step 1 'one': 'actions[0].state': an action needs a state or inspectorSteps"},
        {withStep0({{"actions", {{{"afterSpp", 4}, {"state", {{"render", {{"mis", 1}}}}}}}}}),
         "no error"},  // unknown state keys are the window's business (stateFromJson ignores them too)
        {withStep0({{"actions", {{{"afterSpp", 4}, {"state", {{"render", {{"algorithm", 1}}}}}}}}}),
         "step 1 'one': 'actions[0].state.render.algorithm': expected a string"},
        {withStep0({{"answer", "x"}, {"question", nullptr}}), "step 1 'one': 'answer': an answer needs a question"},
        {withStep0({{"claims", {{{"text", "t"}}}}}), "step 1 'one': 'claims[0].kind': missing"},
        {withStep0({{"claims", {{{"kind", "brighter"}}}}}),
         "step 1 'one': 'claims[0].kind': unknown claim kind 'brighter' (use regionMean, contributes, weightedSum, "
         "coverage, lowerError, error)"},
        {withStep0({{"claims", {{{"kind", "regionMean"}}}}}),
         "step 1 'one': 'claims[0].below': missing (give below or above)"},
        {withStep0({{"claims", {{{"kind", "regionMean"}, {"below", 1}, {"above", 0}}}}}),
         "step 1 'one': 'claims[0].above': give either below or above, not both"},
        {withStep0({{"claims", {{{"kind", "regionMean"}, {"below", "1"}}}}}),
         "step 1 'one': 'claims[0].below': expected a number"},
        {withStep0({{"claims", {{{"kind", "regionMean"}, {"below", 1}, {"region", {0.5, 0, 0.2, 1}}}}}}),
         "step 1 'one': 'claims[0].region': expected [x0, y0, x1, y1] in relative coordinates, 0 <= x0 < x1 <= 1, "
         "0 <= y0 < y1 <= 1"},
        {withStep0({{"claims", {{{"kind", "regionMean"}, {"below", 1}, {"image", "rgb"}}}}}),
         "step 1 'one': 'claims[0].image': expected \"render\" or {\"technique\": [s, t], \"kind\": ...}"},
        {withStep0({{"claims", {{{"kind", "regionMean"}, {"below", 1}, {"image", {{"kind", "weight"}}}}}}}),
         "step 1 'one': 'claims[0].image.technique': missing"},
        {withStep0(
             {{"claims", {{{"kind", "regionMean"}, {"below", 1}, {"image", {{"technique", {1, 1}}, {"kind", "w"}}}}}}}),
         "step 1 'one': 'claims[0].image.kind': unknown image kind 'w' (use weighted, unweighted, weight)"},
        {withStep0({{"claims", {{{"kind", "regionMean"}, {"below", 1}, {"image", {{"technique", {4, 3}}}}}}}}),
         "step 1 'one': 'claims[0].image.technique': (4,3) has path length 6, outside 1..4 (render.maxLength)"},
        {withStep0({{"claims", {{{"kind", "regionMean"}, {"below", 1}, {"technique", {1, 1}}}}}}),
         "step 1 'one': 'claims[0].technique': unknown field"},
        {withStep0({{"claims", {{{"kind", "contributes"}, {"expect", true}}}}}),
         "step 1 'one': 'claims[0].technique': missing"},
        {withStep0({{"claims", {{{"kind", "contributes"}, {"technique", {1}}, {"expect", true}}}}}),
         "step 1 'one': 'claims[0].technique': expected [s, t]"},
        {withStep0({{"claims", {{{"kind", "contributes"}, {"technique", {1, 1}}}}}}),
         "step 1 'one': 'claims[0].expect': missing (true or false)"},
        {withStep0({{"claims", {{{"kind", "contributes"}, {"technique", {1, 1}}, {"expect", false}, {"above", 0.1}}}}}),
         "step 1 'one': 'claims[0].above': only with \"expect\": true"},
        {withStep0({{"claims", {{{"kind", "contributes"}, {"technique", {0, 6}}, {"expect", false}}}}}),
         "step 1 'one': 'claims[0].technique': (0,6) has path length 5, outside 1..4 (render.maxLength)"},
        {withStep0({{"claims", {{{"kind", "weightedSum"}, {"below", 2}}}}}),
         "step 1 'one': 'claims[0].below': out of range [0, 1]"},
        {withStep0({{"claims", {{{"kind", "coverage"}, {"expect", false}}}}}),
         "step 1 'one': 'claims[0].length': give either length or pathClass"},
        {withStep0({{"claims", {{{"kind", "coverage"}, {"length", 2}}}}}),
         "step 1 'one': 'claims[0].expect': missing (true or false)"},
        {withStep0({{"claims", {{{"kind", "coverage"}, {"length", 5}, {"expect", false}}}}}),
         "step 1 'one': 'claims[0].length': longer than render.maxLength 4"},
        {withStep0({{"claims", {{{"kind", "coverage"}, {"length", 1.5}, {"expect", false}}}}}),
         "step 1 'one': 'claims[0].length': expected an integer"},
        {withStep0({{"claims", {{{"kind", "lowerError"}, {"b", {{"spp", 1}}}}}}}),
         "step 1 'one': 'claims[0].a': missing"},
        {withStep0({{"claims", {{{"kind", "lowerError"}, {"a", {{"spp", 0}}}, {"b", json::object()}}}}}),
         "step 1 'one': 'claims[0].a.spp': out of range [1, 1.04858e+06]"},
        {withStep0({{"claims", {{{"kind", "lowerError"}, {"a", {{"sp", 1}}}, {"b", json::object()}}}}}),
         "step 1 'one': 'claims[0].a.sp': unknown field"},
        {withStep0({{"claims",
                     {{{"kind", "lowerError"}, {"a", json::object()}, {"b", json::object()}, {"reference", "exr"}}}}}),
         "step 1 'one': 'claims[0].reference': unknown reference 'exr' (use analytic, converged)"},
        {withStep0({{"claims",
                     {{{"kind", "lowerError"},
                       {"a", {{"state", {{"render", {{"heuristic", "max"}}}}}}},
                       {"b", json::object()}}}}}),
         "step 1 'one': 'claims[0].a.state.render.heuristic': unknown value 'max' (use balance, power, uniform)"},
        {withStep0({{"check", {{"size", {0, 0}}}}}),
         "step 1 'one': 'check.size': expected [width, height] with 1..4096"},
    };
    for (const Case& c : cases) {
        const std::string got = errorOf(c.j);
        EXPECT_EQ(got.substr(0, c.expected.size()), c.expected) << c.j.dump();
    }
    // An error in a later step names that step; its state inherits the earlier ones.
    json j = fullTour();
    j["steps"][1]["claims"] = json::parse(R"([{"kind": "coverage", "length": 9, "expect": true}])");
    EXPECT_EQ(errorOf(j), "step 2 'two': 'claims[0].length': longer than render.maxLength 4");
}

TEST(TourJson, FileErrorsNameTheFile) {
    const auto dir = std::filesystem::temp_directory_path() / "pathlab-tour-json";
    std::filesystem::create_directories(dir);
    const std::string bad = (dir / "bad.json").string(), broken = (dir / "broken.json").string();
    std::ofstream(bad)
        << R"({"title": "T", "steps": [{"title": "Light tracing", "state": {"render": {"seed": "x"}}}]})";
    std::ofstream(broken) << "{\"title\": ";
    auto message = [](const std::string& path) {
        try {
            loadTour(path);
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message(bad), bad + ": step 1 'Light tracing': 'state.render.seed': expected a number");
    EXPECT_EQ(message(broken).rfind(broken + ": not valid JSON (parse error", 0), 0u) << message(broken);
    EXPECT_EQ(message((dir / "none.json").string()), (dir / "none.json").string() + ": cannot open tour file");
    // A number JSON cannot hold is an error of the file too, not an uncaught exception.
    const std::string huge = (dir / "huge.json").string();
    std::ofstream(huge) << R"({"title": "T", "steps": [{"title": "A", "state": {"render": {"seed": 2E444}}}]})";
    EXPECT_EQ(message(huge), huge + ": not valid JSON (number overflow parsing '2E444')");
    // An extra state check (the window's) is applied to each step's resolved state.
    const std::string ok = (dir / "ok.json").string();
    std::ofstream(ok) << R"({"title": "T", "steps": [{"title": "A"}, {"title": "B", "state": {"sceneView": 1}}]})";
    StateCheck check = [](const json& s) {
        if (s.contains("sceneView") && !s["sceneView"].is_object())
            throw std::runtime_error("'sceneView': expected an object");
    };
    EXPECT_NO_THROW(loadTour(ok));
    try {
        loadTour(ok, check);
        ADD_FAILURE() << "no error";
    } catch (const std::exception& e) {
        EXPECT_EQ(std::string(e.what()), ok + ": step 2 'B': 'state.sceneView': expected an object");
    }
}
