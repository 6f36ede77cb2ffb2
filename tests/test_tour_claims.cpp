// Claims measured on headless renders: each kind passes where the closed
// form or an identity says it must, and the same claim made false on purpose
// (a flipped bound, the other expectation, swapped configurations) fails.
// Every built-in tour loads, and every one of its steps renders.
#include <gtest/gtest.h>
#include <cmath>
#include "app/tour_claims.h"
#include "app/tour_json.h"
#include "app/tour_library.h"
#include "app/tour_render.h"
#include "app/tour_state.h"

using namespace pl;
using namespace pl::app;
using nlohmann::json;

namespace {

// One step with the given state and claims, checked at 24x24, 8 spp.
Tour oneStep(const json& state, const json& claims) {
    json j{{"title", "T"},
           {"check", {{"size", {24, 24}}, {"spp", 8}}},
           {"steps", {{{"title", "S"}, {"state", state}, {"claims", claims}}}}};
    return tourFromJson(j);
}

std::vector<ClaimResult> run(const json& state, const json& claims) {
    return evaluateClaims(oneStep(state, claims), 0, 2);
}

const json kFurnace = json::parse(R"({"scene": "furnace", "render": {"algorithm": "bpt", "maxLength": 3}})");

}  // namespace

// The furnace (L_e = 1, rho = 0.5): every t >= 2 sample of length k is exactly
// L_e rho^(k-1), so (1,2)'s unweighted image is 0.5 in every pixel.
TEST(TourClaims, RegionMeanOfATechniqueImageIsTheClosedForm) {
    auto r = run(kFurnace, json::parse(R"([
        {"kind": "regionMean", "image": {"technique": [1, 2], "kind": "unweighted"}, "region": [0.2, 0.2, 0.6, 0.5], "above": 0.4999},
        {"kind": "regionMean", "image": {"technique": [1, 2], "kind": "unweighted"}, "region": [0.2, 0.2, 0.6, 0.5], "below": 0.4999},
        {"kind": "regionMean", "below": 1.76},
        {"kind": "regionMean", "above": 1.76}])"));
    ASSERT_EQ(r.size(), 4u);
    EXPECT_NEAR(r[0].value, 0.5, 1e-6);
    EXPECT_TRUE(r[0].pass);
    EXPECT_FALSE(r[1].pass);  // the same measurement, the bound flipped
    // The image: L = L_e (1 - rho^3) / (1 - rho) = 1.75 (within the t <= 1 noise).
    EXPECT_NEAR(r[2].value, 1.75, 0.005);
    EXPECT_TRUE(r[2].pass);
    EXPECT_FALSE(r[3].pass);
    EXPECT_EQ(r[0].bound, "> 0.4999");
    EXPECT_EQ(r[1].bound, "< 0.4999");
}

TEST(TourClaims, ContributesMeasuresTheTechniquesShare) {
    json pt = kFurnace;
    pt["render"]["algorithm"] = "pt";
    auto r = run(pt, json::parse(R"([
        {"kind": "contributes", "technique": [2, 1], "expect": false},
        {"kind": "contributes", "technique": [2, 1], "expect": true},
        {"kind": "contributes", "technique": [1, 2], "expect": true, "above": 0.1},
        {"kind": "contributes", "technique": [1, 2], "expect": false}])"));
    EXPECT_EQ(r[0].value, 0.0);  // no splats in path tracing
    EXPECT_TRUE(r[0].pass);
    EXPECT_FALSE(r[1].pass);
    // PT's k = 2 is shared by (0,3) and (1,2); the image is 1 + 0.5 + 0.25: (1,2) has a share in (0, 0.5 / 1.75].
    EXPECT_GT(r[2].value, 0.1);
    EXPECT_LE(r[2].value, 0.5 / 1.75 + 1e-6);
    EXPECT_TRUE(r[2].pass);
    EXPECT_FALSE(r[3].pass);
}

TEST(TourClaims, WeightedImagesSumToTheImage) {
    auto r = run(json::parse(R"({"scene": "cornell-smallvcm", "render": {"maxLength": 4}})"),
                 json::parse(R"([{"kind": "weightedSum", "below": 1e-4}, {"kind": "weightedSum", "below": 0}])"));
    EXPECT_LT(r[0].value, 1e-4);
    EXPECT_TRUE(r[0].pass);
    EXPECT_FALSE(r[1].pass);  // below 0: impossible
}

TEST(TourClaims, CoverageUsesTheScenesTechniquePlan) {
    auto r = run(json::parse(R"({"scene": "sds", "render": {"maxLength": 6}})"), json::parse(R"([
        {"kind": "coverage", "pathClass": "L S S D S E", "expect": false},
        {"kind": "coverage", "pathClass": "L S S D S E", "expect": true},
        {"kind": "coverage", "pathClass": "L S S D E", "expect": true},
        {"kind": "coverage", "length": 3, "expect": true},
        {"kind": "coverage", "length": 3, "expect": false}])"));
    EXPECT_TRUE(r[0].pass);
    EXPECT_FALSE(r[1].pass);
    EXPECT_TRUE(r[2].pass);
    EXPECT_EQ(r[3].value, 3.0);  // k = 3 with a point light and a pinhole: (1,3), (2,2), (3,1)
    EXPECT_TRUE(r[3].pass);
    EXPECT_FALSE(r[4].pass);
}

// Point over plane against its closed form: path tracing (next-event estimation
// from a point light) is far less noisy than light tracing on the plane.
TEST(TourClaims, LowerErrorComparesTwoConfigurationsAgainstTheReference) {
    const json state = json::parse(R"({"scene": "point-over-plane", "render": {"algorithm": "pt", "maxLength": 2}})");
    auto r = run(state, json::parse(R"([
        {"kind": "lowerError", "region": [0, 0, 1, 0.45], "a": {"label": "pt", "spp": 8},
         "b": {"label": "lt", "state": {"render": {"algorithm": "lt"}}, "spp": 8}, "reference": "analytic"},
        {"kind": "lowerError", "region": [0, 0, 1, 0.45], "b": {"label": "pt", "spp": 8},
         "a": {"label": "lt", "state": {"render": {"algorithm": "lt"}}, "spp": 8}, "reference": "analytic"},
        {"kind": "error", "region": [0, 0, 1, 0.45], "reference": "analytic", "below": 1e-3},
        {"kind": "error", "region": [0, 0, 1, 0.45], "reference": "analytic", "below": 1e-9}])"));
    EXPECT_LT(r[0].value, 1.0);
    EXPECT_TRUE(r[0].pass);
    EXPECT_NEAR(r[1].value, 1.0 / r[0].value, 1e-9 / r[0].value);  // the same renders, swapped
    EXPECT_FALSE(r[1].pass);
    EXPECT_TRUE(r[2].pass);
    EXPECT_GT(r[2].value, 0.0);
    EXPECT_FALSE(r[3].pass);
    EXPECT_NE(r[0].detail.find("against the closed form"), std::string::npos);
}

TEST(TourClaims, EvaluationIsDeterministic) {
    const json claims = json::parse(R"([{"kind": "regionMean", "region": [0.3, 0.3, 0.5, 0.5], "below": 10}])");
    const json state = json::parse(R"({"scene": "cornell", "render": {"maxLength": 4}})");
    EXPECT_EQ(run(state, claims)[0].value, run(state, claims)[0].value);
}

TEST(TourClaims, ResultLineNamesStepClaimValueBoundVerdict) {
    ClaimResult r;
    r.step = 4;
    r.stepTitle = "Light tracing";
    r.text = "the sphere is black";
    r.value = 0.00012;
    r.bound = "< 0.01";
    r.pass = true;
    EXPECT_EQ(formatClaimResult(r),
              "step 5 'Light tracing' | the sphere is black | measured 0.00012 | bound < 0.01 | PASS");
    r.pass = false;
    r.detail = "x";
    EXPECT_EQ(formatClaimResult(r),
              "step 5 'Light tracing' | the sphere is black | measured 0.00012 (x) | bound < 0.01 | FAIL");
}

TEST(BuiltinTours, LoadAndFollowTheLecture) {
    std::vector<std::string> names;
    for (const TourEntry& t : builtinTours()) names.push_back(t.name);
    ASSERT_NE(std::find(names.begin(), names.end(), "lecture"), names.end());
    ASSERT_NE(std::find(names.begin(), names.end(), "mis"), names.end());
    const Tour lecture = findTour("lecture");
    EXPECT_GE(lecture.steps.size(), 15u);
    // In the lecture's order: importance first, the limits of local sampling and the way out last.
    EXPECT_NE(lecture.steps.front().title.find("measurement equation"), std::string::npos);
    EXPECT_NE(lecture.steps[lecture.steps.size() - 3].title.find("Limits of local path sampling"), std::string::npos);
    EXPECT_NE(lecture.steps.back().title.find("vertex merging"), std::string::npos);
    int claims = 0;
    for (const TourStep& s : lecture.steps) claims += int(s.claims.size());
    EXPECT_GE(claims, 30);
    EXPECT_THROW(findTour("no-such-tour"), std::runtime_error);
}

// Every step's state renders (a small image, one sample per pixel): its scene
// loads, its settings are valid and the image is finite.
TEST(BuiltinTours, EveryStepRenders) {
    for (const TourEntry& e : builtinTours()) {
        const Tour t = findTour(e.file);
        for (size_t i = 0; i < t.steps.size(); ++i) {
            const StepSetup s = stepSetup(resolvedState(t, i));
            auto r = renderStep(s, 16, 16, 1, true, 2);
            ASSERT_EQ(r->film().iterations(), 1u) << e.name << " step " << i + 1;
            double sum = 0;
            for (float v : r->film().image().rgb) {
                ASSERT_TRUE(std::isfinite(v)) << e.name << " step " << i + 1;
                sum += v;
            }
            // Only the step that switches every technique off is black.
            if (s.settings.techniques != "s0" || s.scene != "sds") {
                EXPECT_GT(sum, 0.0) << e.name << " step " << i + 1;
            }
        }
    }
}
