// The pictures of `pathlab tour --export` in GUI builds: each step's focused
// panel drawn headless as the window draws it (the screenshot's GuiApp), and
// for an error step the step's error curves (tour_curves.h) at its check size,
// the renders its claims measure, as a log-log plot.
#include <filesystem>
#include "gui_app.h"
#include "scenes/scene_library.h"
#include "tour_curves.h"
#include "tour_export.h"
#include "viz/headless_context.h"
#include "viz/plot_loglog.h"

namespace pl::app {

namespace {

// The first focused panel that can be drawn alone ("controls" cannot: the render).
std::string drawnPanel(const Tour& tour, size_t i) {
    for (const std::string& p : resolvedFocus(tour, i)) {
        Panel panel;
        if (parsePanel(p, panel)) return p;
    }
    return "render";
}

viz::Rgba8Image errorPlot(const std::vector<TourCurve>& curves) {
    viz::LogLogPlot plot;
    plot.title = "relMSE against render time";
    plot.xLabel = "render time (s)";
    plot.yLabel = "relMSE";
    plot.guideSeries = int(curves.size()) - 1;
    plot.dark = false;
    for (const TourCurve& c : curves) {
        viz::PlotSeries s{c.label, {}};
        for (const CurvePoint& p : c.points) s.points.push_back({p.seconds, p.relMse, 0, 0});
        plot.series.push_back(s);
    }
    return viz::renderLogLogPlot(plot, 960, 600, 2);
}

// The step's state at the export's size and samples; the inspected pixel scaled with the image.
GuiState exportState(const Tour& tour, size_t i, const ExportOptions& o) {
    GuiState st = stateFromJson(resolvedState(tour, i));
    if (o.width > 0 && o.height > 0) {
        if (st.pixel) {
            int w = st.width, h = st.height;
            if (w <= 0) {
                scenes::LoadOptions lo;
                lo.camera = st.camera;
                const Scene s = scenes::loadScene(st.scene, lo);
                w = s.camera.width();
                h = s.camera.height();
            }
            st.pixel = glm::ivec2(st.pixel->x * o.width / w, st.pixel->y * o.height / h);
        }
        st.width = o.width;
        st.height = o.height;
    }
    st.targetSpp = o.spp > 0 ? o.spp : st.targetSpp > 0 ? st.targetSpp : 32;
    st.targetSeconds = 0;
    st.paused = false;
    st.reference.clear();  // error curves are the step's own (tour_curves.h)
    return st;
}

}  // namespace

StateCheck windowStateCheck() {
    return [](const nlohmann::json& s) { (void)stateFromJson(s); };
}

ExportedStep exportStepImage(const Tour& tour, size_t i, const ExportOptions& o, const std::string& png) {
    viz::HeadlessContext context;
    const GuiState st = exportState(tour, i, o);
    ExportedStep out{png, drawnPanel(tour, i), st.targetSpp};
    const std::string path = (std::filesystem::path(o.dir) / png).string();
    if (out.panel == "error") {
        const CheckSettings chk = checkSettings(tour, i);  // the claims' own renders: the same numbers
        auto curves = stepErrorCurves(tour, i, chk.width, chk.height, o.threads);
        if (!curves.empty()) {
            out.spp = int(curves.back().points.back().spp);
            viz::writePng(path, errorPlot(curves));
            return out;
        }
        out.panel = "render";
    }
    GuiApp app(st, o.threads);
    app.update();
    if (!app.session().waitUntilIdle(3600.0)) throw std::runtime_error("rendering did not finish within an hour");
    app.update();
    Panel panel = Panel::Render;
    parsePanel(out.panel, panel);
    viz::writePng(path, app.drawPanel(panel));
    return out;
}

}  // namespace pl::app
