#include "gui_presenter.h"
#include <backends/imgui_impl_opengl3.h>
#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstring>

namespace pl::app {

namespace {

struct Box {
    float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
    bool empty() const { return !(x1 > x0 && y1 > y0); }
    void add(const ImVec2& p) {
        x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    }
    void add(const Box& b) {
        if (!b.empty()) x0 = std::min(x0, b.x0), y0 = std::min(y0, b.y0), x1 = std::max(x1, b.x1), y1 = std::max(y1, b.y1);
    }
    float area() const { return empty() ? 0.f : (x1 - x0) * (y1 - y0); }
    bool overlaps(const Box& b) const { return !empty() && !b.empty() && x0 <= b.x1 && b.x0 <= x1 && y0 <= b.y1 && b.y0 <= y1; }
};

Box fromClip(const ImVec4& c) { return {c.x, c.y, c.z, c.w}; }

bool sameVertex(const ImDrawVert& a, const ImDrawVert& b) { return std::memcmp(&a, &b, sizeof(ImDrawVert)) == 0; }
bool sameClip(const ImVec4& a, const ImVec4& b) { return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w; }

// Bounding box of the vertices [from, to) of a list.
Box vertexBox(const std::vector<ImDrawVert>& v, size_t from, size_t to) {
    Box b;
    for (size_t i = from; i < to; ++i) b.add(v[i].pos);
    return b;
}

// The changed middle of two sequences: [prefix, size - suffix) in each.
template <class T, class Eq>
std::pair<size_t, size_t> changedMiddle(const std::vector<T>& a, const std::vector<T>& b, Eq same) {
    const size_t n = std::min(a.size(), b.size());
    size_t p = 0, q = 0;
    while (p < n && same(a[p], b[p])) ++p;
    while (q < n - p && same(a[a.size() - 1 - q], b[b.size() - 1 - q])) ++q;
    return {p, q};
}

// Damage of one window's draw list between two frames (display coordinates):
// every triangle, in either frame, that uses a changed vertex or sits in the
// changed range of the index buffer (whole triangles: a triangle with one
// changed corner changes pixels beyond that corner).
Box listDamage(const std::vector<ImDrawVert>& oldV, const std::vector<ImDrawIdx>& oldI, const std::vector<ImDrawVert>& newV,
               const std::vector<ImDrawIdx>& newI) {
    auto [p, q] = changedMiddle(oldV, newV, sameVertex);
    auto [pi, qi] = changedMiddle(oldI, newI, [](ImDrawIdx x, ImDrawIdx y) { return x == y; });
    Box d;
    auto triangles = [&](const std::vector<ImDrawVert>& v, const std::vector<ImDrawIdx>& idx, size_t vEnd, size_t iEnd) {
        const size_t i0 = pi / 3 * 3;  // the changed index range, rounded out to whole triangles
        for (size_t t = 0; t + 2 < idx.size(); t += 3) {
            bool changed = t + 3 > i0 && t < iEnd;
            for (int k = 0; k < 3 && !changed; ++k) changed = idx[t + k] >= p && idx[t + k] < vEnd;
            if (!changed) continue;
            for (int k = 0; k < 3; ++k)
                if (idx[t + k] < v.size()) d.add(v[idx[t + k]].pos);
        }
    };
    triangles(oldV, oldI, oldV.size() - q, oldI.size() - qi);
    triangles(newV, newI, newV.size() - q, newI.size() - qi);
    return d;
}

// Pixels [x0, x1) x [y0, y1) of the framebuffer, rows counted from the top.
struct Pixels {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
};

// The scissor the Dear ImGui OpenGL 3 backend (1.86) sets for a clip
// rectangle: glScissor((int)min.x, (int)(fb_height - max.y), (int)(max.x - min.x), (int)(max.y - min.y)).
Pixels backendScissor(const ImVec4& c, ImVec2 off, ImVec2 scale, int fh) {
    const ImVec2 mn((c.x - off.x) * scale.x, (c.y - off.y) * scale.y), mx((c.z - off.x) * scale.x, (c.w - off.y) * scale.y);
    if (mx.x <= mn.x || mx.y <= mn.y) return {};
    const int x = int(mn.x), w = int(mx.x - mn.x), yGl = int(float(fh) - mx.y), h = int(mx.y - mn.y);
    return {x, fh - yGl - h, x + w, fh - yGl};
}

// A clip rectangle for which that backend sets exactly the scissor `p`
// (the quarter pixels keep the truncations on the right side of each integer).
ImVec4 clipFor(const Pixels& p, ImVec2 off, ImVec2 scale) {
    if (p.empty()) return ImVec4(0, 0, 0, 0);
    return ImVec4((float(p.x0) + 0.25f) / scale.x + off.x, (float(p.y0) - 0.5f) / scale.y + off.y,
                  (float(p.x1) + 0.5f) / scale.x + off.x, (float(p.y1) - 0.25f) / scale.y + off.y);
}

}  // namespace

FramePresenter::Result FramePresenter::present(ImDrawData& draw, const std::function<uint64_t(ImTextureID)>& textureVersion,
                                               bool full) {
    const float sx = draw.FramebufferScale.x, sy = draw.FramebufferScale.y;
    const int fw = int(draw.DisplaySize.x * sx), fh = int(draw.DisplaySize.y * sy);
    Result r;
    if (fw <= 0 || fh <= 0) return r;
    if (width_ != fw || height_ != fh) {  // new buffers: draw everything, and probe them again
        full = true;
        direct_ = probed_ = false;
    }
    width_ = fw;
    height_ = fh;
    // Drawing into the back buffer trusts it to keep the last frame; a full
    // redraw now and then repairs the window should a driver stop doing so.
    const auto now = std::chrono::steady_clock::now();
    if (direct_ && now - lastFull_ > std::chrono::seconds(2)) full = true;
    if (probe_) {  // did the back buffer keep the frame drawn through ui_? (Nine rows of it, cheap to read.)
        probe_ = false;
        std::vector<uint8_t> back(size_t(fw) * 4), mine(back.size());
        direct_ = true;
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        for (int k = 0; k < 9 && direct_; ++k) {
            const int y = (fh - 1) * k / 8;
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            glReadBuffer(GL_BACK);
            glReadPixels(0, y, fw, 1, GL_RGBA, GL_UNSIGNED_BYTE, back.data());
            ui_.bind();
            glReadPixels(0, y, fw, 1, GL_RGBA, GL_UNSIGNED_BYTE, mine.data());
            direct_ = back == mine;
        }
        if (direct_) full = true;  // the back buffer may round blending differently from ui_
    }

    // This frame's lists, and the damage against the last frame's.
    std::vector<List> lists;
    lists.reserve(size_t(draw.CmdListsCount));
    for (int i = 0; i < draw.CmdListsCount; ++i) {
        const ImDrawList* l = draw.CmdLists[i];
        List s{l, {l->VtxBuffer.begin(), l->VtxBuffer.end()}, {l->IdxBuffer.begin(), l->IdxBuffer.end()}, {}};
        for (const ImDrawCmd& c : l->CmdBuffer) s.cmds.push_back({c.ClipRect, c.TextureId, textureVersion(c.TextureId), c.VtxOffset});
        lists.push_back(std::move(s));
    }
    // Windows are matched by their draw list. Ones that appeared or vanished
    // (tooltips, popups) are damage where they are or were. A window brought
    // to the front is damage where it was and is: of any two windows whose
    // order changed, one is out of the increasing sequence kept below.
    std::vector<Box> damage;
    auto bounds = [](const List& l) {
        Box clip, v = vertexBox(l.vtx, 0, l.vtx.size());
        for (const Cmd& c : l.cmds) clip.add(fromClip(c.clip));
        return Box{std::max(v.x0, clip.x0), std::max(v.y0, clip.y0), std::min(v.x1, clip.x1), std::min(v.y1, clip.y1)};
    };
    auto find = [](const std::vector<List>& in, const ImDrawList* owner) {
        for (size_t i = 0; i < in.size(); ++i)
            if (in[i].owner == owner) return int(i);
        return -1;
    };
    if (!full) {
        int previous = -1;  // position in last_ of the previous common list
        for (const List& b : lists) {
            const int j = find(last_, b.owner);
            if (j < 0) {
                damage.push_back(bounds(b));  // appeared
                continue;
            }
            if (j < previous) {  // moved in front of windows it was behind: all of it, before and after
                damage.push_back(bounds(last_[size_t(j)]));
                damage.push_back(bounds(b));
                continue;
            }
            previous = j;
            const List& a = last_[size_t(j)];
            Box d;
            const bool sameCmds = a.cmds.size() == b.cmds.size() && std::equal(a.cmds.begin(), a.cmds.end(), b.cmds.begin(),
                                                                                [](const Cmd& x, const Cmd& y) {
                                                                                    return sameClip(x.clip, y.clip) && x.texture == y.texture &&
                                                                                           x.vtxOffset == 0 && y.vtxOffset == 0;
                                                                                });
            // A changed structure (or indices relative to vertex offsets, > 64k vertices): all of the window, before and after.
            if (!sameCmds) {
                d.add(bounds(a));
                d.add(bounds(b));
            } else {
                for (size_t c = 0; c < b.cmds.size(); ++c)
                    if (a.cmds[c].version != b.cmds[c].version) d.add(fromClip(b.cmds[c].clip));
                Box v = listDamage(a.vtx, a.idx, b.vtx, b.idx);
                if (!v.empty()) {
                    // Clip to where the window draws at all.
                    Box where;
                    for (const Cmd& c : b.cmds) where.add(fromClip(c.clip));
                    for (const Cmd& c : a.cmds) where.add(fromClip(c.clip));
                    v = {std::max(v.x0, where.x0), std::max(v.y0, where.y0), std::min(v.x1, where.x1), std::min(v.y1, where.y1)};
                    d.add(v);
                }
            }
            if (!d.empty()) damage.push_back(d);
        }
        for (const List& a : last_)
            if (find(lists, a.owner) < 0) damage.push_back(bounds(a));  // vanished
    }
    last_ = std::move(lists);
    if (full) {
        damage.assign(1, Box{draw.DisplayPos.x, draw.DisplayPos.y, draw.DisplayPos.x + draw.DisplaySize.x,
                             draw.DisplayPos.y + draw.DisplaySize.y});
        lastFull_ = now;
    }
    if (damage.empty()) return r;

    // Whole pixels (antialiased edges reach one pixel out), merged where they overlap.
    const ImVec2 dp = draw.DisplayPos;
    for (Box& b : damage) {
        b.x0 = std::max(0.f, std::floor((b.x0 - dp.x) * sx) - 2.f), b.y0 = std::max(0.f, std::floor((b.y0 - dp.y) * sy) - 2.f);
        b.x1 = std::min(float(fw), std::ceil((b.x1 - dp.x) * sx) + 2.f), b.y1 = std::min(float(fh), std::ceil((b.y1 - dp.y) * sy) + 2.f);
    }
    for (bool merged = true; merged;) {
        merged = false;
        for (size_t i = 0; i < damage.size() && !merged; ++i)
            for (size_t j = i + 1; j < damage.size() && !merged; ++j)
                if (damage[i].overlaps(damage[j])) {
                    damage[i].add(damage[j]);
                    damage.erase(damage.begin() + std::ptrdiff_t(j));
                    merged = true;
                }
    }

    // Re-draw each damage rectangle: clear it, then every command clipped to it.
    if (direct_) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, fw, fh);
    } else {
        ui_.resize(fw, fh);
        ui_.bind();
    }
    std::vector<ImVec4> saved;
    for (const Box& b : damage) {
        if (b.empty()) continue;
        glEnable(GL_SCISSOR_TEST);
        glScissor(GLint(b.x0), GLint(float(fh) - b.y1), GLsizei(b.x1 - b.x0), GLsizei(b.y1 - b.y0));
        glClearColor(0.06f, 0.06f, 0.07f, 1.f);
        glClear(GL_COLOR_BUFFER_BIT);
        glDisable(GL_SCISSOR_TEST);
        saved.clear();
        // Each command draws exactly the pixels of its full-redraw scissor that lie in the box.
        const Pixels box{int(b.x0), int(b.y0), int(b.x1), int(b.y1)};
        for (int i = 0; i < draw.CmdListsCount; ++i)
            for (ImDrawCmd& c : draw.CmdLists[i]->CmdBuffer) {
                saved.push_back(c.ClipRect);
                const Pixels full = backendScissor(c.ClipRect, draw.DisplayPos, draw.FramebufferScale, fh);
                const Pixels cut{std::max(full.x0, box.x0), std::max(full.y0, box.y0), std::min(full.x1, box.x1), std::min(full.y1, box.y1)};
                c.ClipRect = clipFor(cut, draw.DisplayPos, draw.FramebufferScale);
            }
        ImGui_ImplOpenGL3_RenderDrawData(&draw);
        size_t k = 0;
        for (int i = 0; i < draw.CmdListsCount; ++i)
            for (ImDrawCmd& c : draw.CmdLists[i]->CmdBuffer) c.ClipRect = saved[k++];
        r.fraction += double(b.area()) / (double(fw) * fh);
    }
    r.drawn = true;
    if (direct_) return r;
    // To the screen; after the swap, see whether the back buffer keeps it.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, ui_.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, fw, fh, 0, 0, fw, fh, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (!probed_) probe_ = probed_ = true;
    return r;
}

long FramePresenter::verify(ImDrawData& draw) {
    const int fw = width_, fh = height_;
    if (fw <= 0 || fh <= 0) return 0;
    // The incremental result, then a full redraw into the same kind of target
    // (formats may round blending differently).
    viz::Rgba8Image mine, full;
    if (direct_) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glReadBuffer(GL_BACK);
        mine = viz::readFramebuffer(fw, fh);
        glViewport(0, 0, fw, fh);
        glClearColor(0.06f, 0.06f, 0.07f, 1.f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(&draw);
        full = viz::readFramebuffer(fw, fh);  // and the back buffer holds the full redraw, equal if all is well
    } else {
        mine = ui_.read();
        check_.resize(fw, fh);
        check_.bind();
        glClearColor(0.06f, 0.06f, 0.07f, 1.f);
        glClear(GL_COLOR_BUFFER_BIT);
        ImGui_ImplOpenGL3_RenderDrawData(&draw);
        full = check_.read();
    }
    long differ = 0;
    for (size_t i = 0; i < mine.pixels.size(); i += 4) differ += std::memcmp(&mine.pixels[i], &full.pixels[i], 4) != 0;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return differ;
}

}  // namespace pl::app
