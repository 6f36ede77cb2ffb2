// `pathlab converge` draws convergence.png where its numbers say: every
// point of summary.csv (the mean relMSE over the runs at each checkpoint)
// lies, in its configuration's colour, where the plot's frame (plotFrame,
// the mapping drawLogLogPlot uses) puts it in the written image.
#include <gtest/gtest.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stb/stb_image.h>
#include "viz/plot_loglog.h"

using namespace pl;
using namespace pl::viz;

namespace {

std::vector<std::vector<std::string>> readCsv(const std::string& path) {
    std::ifstream f(path);
    std::vector<std::vector<std::string>> rows;
    for (std::string line; std::getline(f, line);) {
        std::stringstream ss(line);
        std::vector<std::string> row;
        for (std::string c; std::getline(ss, c, ',');) row.push_back(c);
        rows.push_back(row);
    }
    return rows;
}

bool near(const unsigned char* img, int w, int h, glm::vec2 p, const Colour& c, int radius) {
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            const int x = int(p.x) + dx, y = int(p.y) + dy;
            if (x < 0 || y < 0 || x >= w || y >= h) continue;
            const unsigned char* px = &img[(size_t(y) * w + x) * 3];
            if (std::abs(px[0] - c.x * 255.f) < 3 && std::abs(px[1] - c.y * 255.f) < 3 &&
                std::abs(px[2] - c.z * 255.f) < 3)
                return true;
        }
    return false;
}

}  // namespace

TEST(ConvergePlot, DrawsEverySummaryPointWhereTheFrameMapsIt) {
    char tmpl[] = "/tmp/pathlab-converge-plot-XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    const std::string dir = tmpl;
    const std::string cmd = std::string(PATHLAB_BINARY_DIR) +
                            "/pathlab converge --scene furnace --size 16x16 --algos lt,bpt --spp 16 --runs 2 "
                            "--checkpoints 4 --max-length 4 --threads 2 --quiet --out '" +
                            dir + "' >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    // The plot as the summary describes it: one series per configuration, x = spp, y = mean relMSE.
    LogLogPlot plot;
    plot.title = "furnace: error against render time, mean of 2 runs (bars: min..max)";
    plot.xLabel = "samples per pixel";
    plot.yLabel = "relMSE = mean (x-ref)^2/(ref^2+0.01)";
    plot.guideLabel = "slope -1 (MSE ~ 1/N)";
    const auto rows = readCsv(dir + "/summary.csv");
    ASSERT_GE(rows.size(), 2u);
    const auto& head = rows[0];
    auto col = [&](const std::string& name) {
        return size_t(std::find(head.begin(), head.end(), name) - head.begin());
    };
    for (size_t i = 1; i < rows.size(); ++i) {
        const auto& r = rows[i];
        if (plot.series.empty() || plot.series.back().label != r[col("config")]) plot.series.push_back({r[0], {}});
        plot.series.back().points.push_back({std::stod(r[col("spp")]), std::stod(r[col("relmse_mean")]),
                                             std::stod(r[col("relmse_min")]), std::stod(r[col("relmse_max")])});
    }
    ASSERT_EQ(plot.series.size(), 2u);
    int w = 0, h = 0, n = 0;
    unsigned char* img = stbi_load((dir + "/convergence.png").c_str(), &w, &h, &n, 3);
    ASSERT_NE(img, nullptr);
    const PlotFrame f = plotFrame({0, 0, float(w), float(h)}, plot, 2);
    int checked = 0;
    for (size_t i = 0; i < plot.series.size(); ++i)
        for (const PlotPoint& p : plot.series[i].points) {
            ASSERT_GT(p.y, 0) << "light tracing and BPT have noise on the furnace";
            const glm::vec2 at = f.at(p.x, p.y);
            EXPECT_TRUE(at.x >= f.axes.x0 - 0.5f && at.x <= f.axes.x1 + 0.5f && at.y >= f.axes.y0 - 0.5f &&
                        at.y <= f.axes.y1 + 0.5f)
                << plot.series[i].label << " at " << p.x << " spp";
            bool covered = false;  // by a later curve's marker
            for (size_t j = i + 1; j < plot.series.size(); ++j)
                for (const PlotPoint& q : plot.series[j].points)
                    covered = covered || glm::length(f.at(q.x, q.y) - at) < 16;
            if (covered) continue;
            EXPECT_TRUE(near(img, w, h, at, seriesColour(int(i), true), 2))
                << plot.series[i].label << " point at " << p.x << " spp, relMSE " << p.y;
            ++checked;
        }
    EXPECT_GE(checked, 4);
    stbi_image_free(img);
    std::filesystem::remove_all(dir);
}
