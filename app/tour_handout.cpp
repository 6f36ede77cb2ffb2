// The handout of `pathlab tour --export`: index.html and index.md.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include "tour_export.h"

namespace pl::app {

namespace {

std::string html(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '<')
            out += "&lt;";
        else if (c == '>')
            out += "&gt;";
        else if (c == '&')
            out += "&amp;";
        else if (c == '"')
            out += "&quot;";
        else if (c == '\n')
            out += "<br>\n";
        else
            out += c;
    }
    return out;
}

// Markdown: keep the caption's lines (two trailing spaces break a line).
std::string md(const std::string& s) {
    std::string out;
    for (char c : s) out += c == '\n' ? std::string("  \n") : std::string(1, c);
    return out;
}

std::string actionText(const TimedAction& a) {
    std::string when = a.afterSpp > 0 ? "after " + std::to_string(a.afterSpp) + " spp"
                                      : "after " + std::to_string(a.afterSeconds) + " s";
    std::string what;
    if (!a.state.empty()) what += "set " + a.state.dump();
    if (a.inspectorSteps != 0)
        what += std::string(what.empty() ? "" : ", ") + "step the inspector by " + std::to_string(a.inspectorSteps);
    return when + ": " + what;
}

void writeFile(const std::string& path, const std::string& text) {
    std::ofstream f(path);
    f << text;
    if (!f) throw std::runtime_error(path + ": cannot write");
}

}  // namespace

void writeHandout(const Tour& tour, const std::vector<ExportedStep>& steps, const std::string& dir) {
    std::string h = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + html(tour.title) +
                    "</title>\n<style>body{font-family:sans-serif;max-width:52em;margin:auto;line-height:1.4}"
                    "img{max-width:100%;border:1px solid #ccc}.q{background:#f4f4f4;padding:.5em}</style>"
                    "</head><body>\n<h1>" +
                    html(tour.title) + "</h1>\n<p>" + html(tour.description) + "</p>\n";
    std::string m = "# " + tour.title + "\n\n" + md(tour.description) + "\n\n";
    for (size_t i = 0; i < tour.steps.size() && i < steps.size(); ++i) {
        const TourStep& s = tour.steps[i];
        const std::string n = std::to_string(i + 1);
        h += "<h2 id=\"step-" + n + "\">" + n + ". " + html(s.title) + "</h2>\n<p>" + html(s.caption) +
             "</p>\n<p><img src=\"" + steps[i].png + "\" alt=\"" + html(s.title) + "\"><br><small>" + steps[i].panel +
             " panel, " + std::to_string(steps[i].spp) + " spp</small></p>\n";
        m += "## " + n + ". " + s.title + "\n\n" + md(s.caption) + "\n\n![" + s.title + "](" + steps[i].png + ")  \n*" +
             steps[i].panel + " panel, " + std::to_string(steps[i].spp) + " spp*\n\n";
        for (const TimedAction& a : s.actions) {
            h += "<p><em>Then, " + html(actionText(a)) + "</em></p>\n";
            m += "*Then, " + actionText(a) + "*\n\n";
        }
        if (!s.question.empty()) {
            h += "<div class=\"q\"><p><b>Question:</b> " + html(s.question) + "</p>\n";
            m += "**Question:** " + md(s.question) + "\n\n";
            if (!s.answer.empty()) {
                h += "<details><summary>Answer</summary><p>" + html(s.answer) + "</p></details>\n";
                m += "<details><summary>Answer</summary>\n\n" + md(s.answer) + "\n\n</details>\n\n";
            }
            h += "</div>\n";
        }
        if (!s.claims.empty()) {
            h += "<p>Checked by <code>pathlab tour --check</code>:</p><ul>\n";
            m += "Checked by `pathlab tour --check`:\n\n";
            for (const Claim& c : s.claims) {
                h += "<li>" + html(claimText(c)) + "</li>\n";
                m += "- " + claimText(c) + "\n";
            }
            h += "</ul>\n";
            m += "\n";
        }
    }
    h += "</body></html>\n";
    writeFile((std::filesystem::path(dir) / "index.html").string(), h);
    writeFile((std::filesystem::path(dir) / "index.md").string(), m);
}

int exportTour(const Tour& tour, const ExportOptions& o) {
    std::error_code ec;
    std::filesystem::create_directories(o.dir, ec);
    if (!std::filesystem::is_directory(o.dir)) throw std::runtime_error(o.dir + ": cannot create directory");
    std::vector<ExportedStep> steps;
    for (size_t i = 0; i < tour.steps.size(); ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "step-%02zu.png", i + 1);
        steps.push_back(exportStepImage(tour, i, o, name));
        if (!o.quiet)
            std::printf("step %zu '%s': %s/%s (%s, %d spp)\n", i + 1, tour.steps[i].title.c_str(), o.dir.c_str(), name,
                        steps.back().panel.c_str(), steps.back().spp);
    }
    writeHandout(tour, steps, o.dir);
    if (!o.quiet) std::printf("handout: %s/index.html, %s/index.md\n", o.dir.c_str(), o.dir.c_str());
    return 0;
}

}  // namespace pl::app
