#include "tour_json.h"
#include <fstream>
#include "json_fields.h"
#include "tour_state.h"

namespace pl::app {

using nlohmann::json;

namespace {

CheckSettings readCheck(const JsonFields& f, CheckSettings c) {
    f.onlyKeys({"size", "spp"});
    if (f.has("size")) {
        auto wh = f.intPair("size", 1, 4096, "[width, height] with 1..4096");
        c.width = wh[0];
        c.height = wh[1];
    }
    c.spp = f.integer("spp", c.spp, 1, 1 << 20);
    return c;
}

std::vector<std::string> readPanels(const json& j, const JsonFields& f, const char* key) {
    const json& v = j.at(key);
    if (!v.is_array()) f.fail(key, "expected an array of panel names");
    std::vector<std::string> out;
    for (size_t i = 0; i < v.size(); ++i) {
        const std::string where = std::string(key) + "[" + std::to_string(i) + "]";
        if (!v[i].is_string()) f.fail(where, "expected a panel name");
        const std::string name = v[i].get<std::string>();
        bool known = false;
        for (const std::string& p : tourPanelNames()) known = known || p == name;
        if (!known) f.fail(where, "unknown panel '" + name + "' (use render, controls, scene, grid, inspector, error)");
        out.push_back(name);
    }
    return out;
}

json readPatch(const JsonFields& f, const char* key) {
    if (!f.has(key)) return json::object();
    if (!f.at(key).is_object()) f.fail(key, "expected an object (a partial state)");
    return f.at(key);
}

Region readRegion(const JsonFields& f) {
    Region r;
    if (!f.has("region")) return r;
    const json& v = f.at("region");
    const char* shape = "expected [x0, y0, x1, y1] in relative coordinates, 0 <= x0 < x1 <= 1, 0 <= y0 < y1 <= 1";
    if (!v.is_array() || v.size() != 4) f.fail("region", shape);
    for (const json& x : v)
        if (!x.is_number() || !(x.get<double>() >= 0 && x.get<double>() <= 1)) f.fail("region", shape);
    r = {v[0].get<double>(), v[1].get<double>(), v[2].get<double>(), v[3].get<double>()};
    if (!(r.x0 < r.x1 && r.y0 < r.y1)) f.fail("region", shape);
    return r;
}

ClaimImage readImage(const JsonFields& f) {
    ClaimImage im;
    if (!f.has("image")) return im;
    const json& v = f.at("image");
    if (v.is_string() && v.get<std::string>() == "render") return im;
    if (!v.is_object()) f.fail("image", "expected \"render\" or {\"technique\": [s, t], \"kind\": ...}");
    JsonFields g = f.object("image");
    g.onlyKeys({"technique", "kind"});
    if (!g.has("technique")) g.fail("technique", "missing");
    auto t = g.intPair("technique", 0, 64, "[s, t]");
    im.technique = {t[0], t[1]};
    im.kind = g.string("kind", im.kind);
    if (im.kind != "weighted" && im.kind != "unweighted" && im.kind != "weight")
        g.fail("kind", "unknown image kind '" + im.kind + "' (use weighted, unweighted, weight)");
    return im;
}

ErrorConfig readErrorConfig(const JsonFields& c, const char* key) {
    if (!c.has(key)) c.fail(key, "missing");
    JsonFields f = c.object(key);
    f.onlyKeys({"label", "state", "spp"});
    ErrorConfig e;
    e.label = f.string("label", key);
    e.state = readPatch(f, "state");
    e.spp = f.integer("spp", e.spp, 1, 1 << 20);
    return e;
}

void readBounds(const JsonFields& f, Claim& c, bool required) {
    if (f.has("below")) c.below = f.number("below", 0, -1e30, 1e30);
    if (f.has("above")) c.above = f.number("above", 0, -1e30, 1e30);
    if (c.below && c.above) f.fail("above", "give either below or above, not both");
    if (required && !c.below && !c.above) f.fail("below", "missing (give below or above)");
}

Claim readClaim(const JsonFields& f) {
    Claim c;
    if (!f.has("kind")) f.fail("kind", "missing");
    c.kind = f.string("kind", "");
    c.text = f.string("text", "");
    if (c.kind == "regionMean") {
        f.onlyKeys({"kind", "text", "region", "image", "below", "above"});
        c.region = readRegion(f);
        c.image = readImage(f);
        readBounds(f, c, true);
    } else if (c.kind == "contributes") {
        f.onlyKeys({"kind", "text", "technique", "expect", "above"});
        if (!f.has("technique")) f.fail("technique", "missing");
        auto t = f.intPair("technique", 0, 64, "[s, t]");
        c.technique = {t[0], t[1]};
        if (!f.has("expect")) f.fail("expect", "missing (true or false)");
        c.expect = f.boolean("expect", false);
        if (!c.expect && f.has("above")) f.fail("above", "only with \"expect\": true");
        c.above = f.number("above", 0, 0, 1);
    } else if (c.kind == "weightedSum") {
        f.onlyKeys({"kind", "text", "below"});
        c.below = f.number("below", 1e-4, 0, 1);
    } else if (c.kind == "coverage") {
        f.onlyKeys({"kind", "text", "length", "pathClass", "expect"});
        if (f.has("length") == f.has("pathClass")) f.fail("length", "give either length or pathClass");
        c.length = f.integer("length", 0, 1, 64);
        c.pathClass = f.string("pathClass", "");
        if (f.has("pathClass") && c.pathClass.empty()) f.fail("pathClass", "empty");
        if (!f.has("expect")) f.fail("expect", "missing (true or false)");
        c.expect = f.boolean("expect", false);
    } else if (c.kind == "lowerError") {
        f.onlyKeys({"kind", "text", "a", "b", "reference", "referenceSpp", "region", "below"});
        c.a = readErrorConfig(f, "a");
        c.b = readErrorConfig(f, "b");
        c.reference = f.string("reference", c.reference);
        if (c.reference != "analytic" && c.reference != "converged")
            f.fail("reference", "unknown reference '" + c.reference + "' (use analytic, converged)");
        c.referenceSpp = f.integer("referenceSpp", c.referenceSpp, 1, 1 << 20);
        c.region = readRegion(f);
        c.below = f.number("below", 1, 0, 1e30);
    } else if (c.kind == "error") {
        f.onlyKeys({"kind", "text", "reference", "referenceSpp", "region", "below"});
        c.reference = f.string("reference", c.reference);
        if (c.reference != "analytic" && c.reference != "converged")
            f.fail("reference", "unknown reference '" + c.reference + "' (use analytic, converged)");
        c.referenceSpp = f.integer("referenceSpp", c.referenceSpp, 1, 1 << 20);
        c.region = readRegion(f);
        if (!f.has("below")) f.fail("below", "missing");
        c.below = f.number("below", 1, 0, 1e30);
    } else {
        f.fail("kind", "unknown claim kind '" + c.kind +
                           "' (use regionMean, contributes, weightedSum, coverage, lowerError, error)");
    }
    return c;
}

TimedAction readAction(const JsonFields& f) {
    f.onlyKeys({"afterSpp", "afterSeconds", "state", "inspectorSteps"});
    TimedAction a;
    if (f.has("afterSpp") == f.has("afterSeconds")) f.fail("afterSpp", "give either afterSpp or afterSeconds");
    a.afterSpp = f.integer("afterSpp", 0, 1, 1 << 30);
    a.afterSeconds = f.number("afterSeconds", 0, 1e-3, 1e7);
    a.state = readPatch(f, "state");
    a.inspectorSteps = f.integer("inspectorSteps", 0, -(1 << 20), 1 << 20);
    if (a.state.empty() && a.inspectorSteps == 0) f.fail("state", "an action needs a state or inspectorSteps");
    return a;
}

template <class T, class Read>
std::vector<T> readArray(const json& j, const JsonFields& f, const char* key, Read read) {
    std::vector<T> out;
    if (!f.has(key)) return out;
    const json& v = j.at(key);
    if (!v.is_array()) f.fail(key, "expected an array");
    for (size_t i = 0; i < v.size(); ++i) {
        const std::string where = f.where(std::string(key) + "[" + std::to_string(i) + "]");
        if (!v[i].is_object()) throw std::runtime_error("'" + where + "': expected an object");
        out.push_back(read(JsonFields(v[i], where)));
    }
    return out;
}

TourStep readStep(const json& j) {
    if (!j.is_object()) throw std::runtime_error("expected an object");
    JsonFields f(j, "");
    f.onlyKeys({"title", "caption", "state", "inherit", "panels", "focus", "actions", "question", "answer", "claims",
                "check"});
    TourStep s;
    s.title = f.string("title", "");
    if (s.title.empty()) f.fail("title", "missing");
    s.caption = f.text("caption");
    s.state = readPatch(f, "state");
    s.inherit = f.boolean("inherit", true);
    if (f.has("panels")) s.panels = readPanels(j, f, "panels");
    if (f.has("focus")) s.focus = readPanels(j, f, "focus");
    s.actions = readArray<TimedAction>(j, f, "actions", readAction);
    s.question = f.text("question");
    s.answer = f.text("answer");
    if (!s.answer.empty() && s.question.empty()) f.fail("answer", "an answer needs a question");
    s.claims = readArray<Claim>(j, f, "claims", readClaim);
    if (f.has("check")) s.check = readCheck(f.object("check"), CheckSettings{});
    return s;
}

// Re-throws a state error "'render.x': ..." as "'PREFIX.render.x': ...".
void checkState(const json& state, const std::string& prefix, const StateCheck& extra, StepSetup* out = nullptr) {
    try {
        StepSetup s = stepSetup(state);
        if (extra) extra(state);
        if (out) *out = s;
    } catch (const std::exception& e) {
        std::string m = e.what();
        throw std::runtime_error(m.rfind("'", 0) == 0 ? "'" + prefix + "." + m.substr(1) : "'" + prefix + "': " + m);
    }
}

void checkTechnique(const std::pair<int, int>& st, int maxLength, const std::string& where) {
    const int k = st.first + st.second - 1;
    if (k < 1 || k > maxLength)
        throw std::runtime_error("'" + where + "': (" + std::to_string(st.first) + "," + std::to_string(st.second) +
                                 ") has path length " + std::to_string(k) + ", outside 1.." +
                                 std::to_string(maxLength) + " (render.maxLength)");
}

// What the step's fields mean in its resolved state.
void checkResolved(const Tour& tour, size_t i, const StateCheck& extra) {
    const TourStep& step = tour.steps[i];
    const json state = resolvedState(tour, i);
    StepSetup setup;
    checkState(state, "state", extra, &setup);
    const auto panels = resolvedPanels(tour, i);
    for (const std::string& p : resolvedFocus(tour, i))
        if (std::find(panels.begin(), panels.end(), p) == panels.end())
            throw std::runtime_error("'focus': panel '" + p + "' is not among the visible panels");
    for (size_t a = 0; a < step.actions.size(); ++a) {
        json s = state;
        s.merge_patch(step.actions[a].state);
        checkState(s, "actions[" + std::to_string(a) + "].state", extra);
    }
    for (size_t c = 0; c < step.claims.size(); ++c) {
        const Claim& cl = step.claims[c];
        const std::string where = "claims[" + std::to_string(c) + "]";
        if (cl.kind == "contributes") checkTechnique(cl.technique, setup.settings.maxLength, where + ".technique");
        if (cl.image.technique)
            checkTechnique(*cl.image.technique, setup.settings.maxLength, where + ".image.technique");
        if (cl.kind == "coverage" && cl.length > setup.settings.maxLength)
            throw std::runtime_error("'" + where + ".length': longer than render.maxLength " +
                                     std::to_string(setup.settings.maxLength));
        for (const ErrorConfig* e : {&cl.a, &cl.b}) {
            json s = state;
            s.merge_patch(e->state);
            checkState(s, where + (e == &cl.a ? ".a" : ".b") + ".state", extra);
        }
    }
}

}  // namespace

Tour tourFromJson(const json& j, const StateCheck& extra) {
    if (!j.is_object()) throw std::runtime_error("expected a JSON object");
    JsonFields top(j, "");
    top.onlyKeys({"version", "title", "description", "check", "steps"});
    (void)top.integer("version", 1, 1, 1);
    Tour tour;
    tour.title = top.string("title", "");
    if (tour.title.empty()) top.fail("title", "missing");
    tour.description = top.text("description");
    if (top.has("check")) tour.check = readCheck(top.object("check"), tour.check);
    if (!top.has("steps") || !j.at("steps").is_array() || j.at("steps").empty())
        top.fail("steps", "expected a non-empty array of steps");
    const json& steps = j.at("steps");
    for (size_t i = 0; i < steps.size(); ++i) {
        const json& sj = steps[i];
        const std::string title = sj.is_object() && sj.contains("title") && sj.at("title").is_string()
                                      ? sj.at("title").get<std::string>()
                                      : "";
        try {
            tour.steps.push_back(readStep(sj));
            checkResolved(tour, i, extra);
        } catch (const std::exception& e) {
            throw std::runtime_error("step " + std::to_string(i + 1) + (title.empty() ? "" : " '" + title + "'") +
                                     ": " + e.what());
        }
    }
    return tour;
}

namespace {
json claimToJson(const Claim& c) {
    json j{{"kind", c.kind}};
    if (!c.text.empty()) j["text"] = c.text;
    const bool region = c.region.x0 != 0 || c.region.y0 != 0 || c.region.x1 != 1 || c.region.y1 != 1;
    if (region && (c.kind == "regionMean" || c.kind == "lowerError" || c.kind == "error"))
        j["region"] = {c.region.x0, c.region.y0, c.region.x1, c.region.y1};
    if (c.kind == "regionMean" && c.image.technique)
        j["image"] = {{"technique", {c.image.technique->first, c.image.technique->second}}, {"kind", c.image.kind}};
    if (c.kind == "contributes") j["technique"] = {c.technique.first, c.technique.second};
    if (c.kind == "contributes" || c.kind == "coverage") j["expect"] = c.expect;
    if (c.kind == "coverage") {
        if (c.pathClass.empty())
            j["length"] = c.length;
        else
            j["pathClass"] = c.pathClass;
    }
    if (c.kind == "lowerError") {
        for (const ErrorConfig* e : {&c.a, &c.b})
            j[e == &c.a ? "a" : "b"] = {{"label", e->label}, {"state", e->state}, {"spp", e->spp}};
    }
    if (c.kind == "lowerError" || c.kind == "error") {
        j["reference"] = c.reference;
        j["referenceSpp"] = c.referenceSpp;
    }
    if (c.below) j["below"] = *c.below;
    if (c.above && !(c.kind == "contributes" && !c.expect)) j["above"] = *c.above;
    return j;
}

json checkToJson(const CheckSettings& c) { return {{"size", {c.width, c.height}}, {"spp", c.spp}}; }

json stepToJson(const TourStep& s) {
    json j{{"title", s.title}};
    if (!s.caption.empty()) j["caption"] = s.caption;
    if (!s.state.empty()) j["state"] = s.state;
    if (!s.inherit) j["inherit"] = false;
    if (s.panels) j["panels"] = *s.panels;
    if (s.focus) j["focus"] = *s.focus;
    for (const TimedAction& a : s.actions) {
        json aj = json::object();
        if (a.afterSpp > 0) aj["afterSpp"] = a.afterSpp;
        if (a.afterSeconds > 0) aj["afterSeconds"] = a.afterSeconds;
        if (!a.state.empty()) aj["state"] = a.state;
        if (a.inspectorSteps != 0) aj["inspectorSteps"] = a.inspectorSteps;
        j["actions"].push_back(aj);
    }
    if (!s.question.empty()) j["question"] = s.question;
    if (!s.answer.empty()) j["answer"] = s.answer;
    for (const Claim& c : s.claims) j["claims"].push_back(claimToJson(c));
    if (s.check) j["check"] = checkToJson(*s.check);
    return j;
}
}  // namespace

json tourToJson(const Tour& tour) {
    json j{{"version", 1}, {"title", tour.title}};
    if (!tour.description.empty()) j["description"] = tour.description;
    j["check"] = checkToJson(tour.check);
    j["steps"] = json::array();
    for (const TourStep& s : tour.steps) j["steps"].push_back(stepToJson(s));
    return j;
}

Tour loadTour(const std::string& path, const StateCheck& extra) {
    const json j = readJsonFile(path, "tour file");
    try {
        Tour t = tourFromJson(j, extra);
        t.source = path;
        return t;
    } catch (const std::exception& e) {
        throw std::runtime_error(path + ": " + e.what());
    }
}

void saveTour(const std::string& path, const Tour& tour) {
    std::ofstream f(path);
    if (!f) throw std::runtime_error(path + ": cannot write tour file");
    f << tourToJson(tour).dump(2) << "\n";
    if (!f) throw std::runtime_error(path + ": cannot write tour file");
}

}  // namespace pl::app
