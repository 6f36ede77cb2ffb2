#include "technique.h"
#include <sstream>
#include <stdexcept>
#include "scene.h"

namespace pl {

std::string techniqueName(const Technique& st) {
    if (st.merge) return "k" + std::to_string(st.k()) + " (merge)";
    return "k" + std::to_string(st.k()) + " (s=" + std::to_string(st.s) + ",t=" + std::to_string(st.t) + ")";
}

std::string techniqueLabel(const Technique& st) {
    if (st.merge) return "m" + std::to_string(st.k());
    return "(" + std::to_string(st.s) + "," + std::to_string(st.t) + ")";
}

TechniqueMask TechniqueMask::all(int maxLength) {
    TechniqueMask m;
    m.maxLength_ = maxLength;
    m.bits_.assign(size_t(maxLength + 2) * (maxLength + 2), 1);
    m.mergeBits_.assign(size_t(maxLength) + 1, 1);
    return m;
}

bool TechniqueMask::enabled(int s, int t) const {
    if (bits_.empty()) return true;
    if (s < 0 || t < 0 || s > maxLength_ + 1 || t > maxLength_ + 1) return false;
    return bits_[index(s, t)] != 0;
}

void TechniqueMask::set(int s, int t, bool on) {
    if (s >= 0 && t >= 0 && s <= maxLength_ + 1 && t <= maxLength_ + 1) bits_[index(s, t)] = on;
}

bool TechniqueMask::mergeEnabled(int k) const {
    if (mergeBits_.empty()) return true;
    return k >= 2 && k <= maxLength_ && mergeBits_[size_t(k)] != 0;
}

void TechniqueMask::setMerge(int k, bool on) {
    if (k >= 2 && k <= maxLength_) mergeBits_[size_t(k)] = on;
}

bool TechniqueMask::isAll() const {
    for (int k = 1; k <= maxLength_; ++k) {
        for (int s = 0; s <= k + 1; ++s)
            if (!enabled(s, k + 1 - s)) return false;
        if (k >= 2 && !mergeEnabled(k)) return false;
    }
    return true;
}

void TechniqueMask::setAll(bool on) {
    std::fill(bits_.begin(), bits_.end(), on);
    std::fill(mergeBits_.begin(), mergeBits_.end(), on);
}

namespace {
int parseNumber(const std::string& text, size_t& pos) {
    size_t start = pos;
    while (pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos]))) ++pos;
    if (pos == start) throw std::invalid_argument("bad technique '" + text + "': expected a number");
    if (pos - start > 6) throw std::invalid_argument("bad technique '" + text + "': number too large");
    return std::stoi(text.substr(start, pos - start));
}
}  // namespace

// One item of the list (without its '-'): all, none, m, merge, mN, or any of sN tN kN.
void TechniqueMask::applyItem(const std::string& item, const std::string& body, bool on) {
    const int K = maxLength_;
    if (body == "all") return setAll(on);
    if (body == "none") return setAll(false);
    if (body == "m" || body == "merge") {
        for (int k = 2; k <= K; ++k) setMerge(k, on);
        return;
    }
    if (body[0] == 'm') {
        size_t pos = 1;
        const int k = parseNumber(body, pos);
        if (pos != body.size() || k < 2 || k > K)
            throw std::invalid_argument("bad technique '" + item + "': merges have lengths m2 .. m" +
                                        std::to_string(K) + " (K = " + std::to_string(K) + ")");
        return setMerge(k, on);
    }
    int s = -1, t = -1, k = -1;
    size_t pos = 0;
    while (pos < body.size()) {
        char c = body[pos++];
        if (c == 's')
            s = parseNumber(body, pos);
        else if (c == 't')
            t = parseNumber(body, pos);
        else if (c == 'k')
            k = parseNumber(body, pos);
        else
            throw std::invalid_argument("bad technique '" + item + "': use all, none, sN, tN, kN, sNtM, mN or m");
    }
    for (int kk = 1; kk <= K; ++kk)
        for (int ss2 = 0; ss2 <= kk + 1; ++ss2) {
            int tt = kk + 1 - ss2;
            if ((s < 0 || s == ss2) && (t < 0 || t == tt) && (k < 0 || k == kk)) set(ss2, tt, on);
        }
    if (k >= 0 && s < 0 && t < 0) setMerge(k, on);  // kN: every technique of length N, its merges too
}

TechniqueMask TechniqueMask::parse(const std::string& list, int maxLength) {
    TechniqueMask m = all(maxLength);
    m.setAll(false);
    std::stringstream ss(list);
    std::string item;
    bool any = false;
    while (std::getline(ss, item, ',')) {
        item.erase(0, item.find_first_not_of(" \t"));
        item.erase(item.find_last_not_of(" \t") + 1);
        if (item.empty()) continue;
        bool on = true;
        std::string body = item;
        if (body[0] == '-') {
            on = false;
            body = body.substr(1);
        }
        if (body.empty()) throw std::invalid_argument("bad technique '" + item + "': nothing after '-'");
        if (!any && on == false) m.setAll(true);  // "-s0" alone means all but s0
        any = true;
        m.applyItem(item, body, on);
    }
    if (!any) throw std::invalid_argument("empty technique list");
    return m;
}

TechniquePlan::TechniquePlan(const Scene& scene, int maxLength, const TechniqueMask& mask) : maxLength_(maxLength) {
    bool hittableLight = false, connectableLight = false, onlyDirectional = true;
    for (const Light& l : scene.lights) {
        if (!l.isDelta()) hittableLight = true;
        if (l.type != LightType::Directional) onlyDirectional = false;
        connectableLight = true;
    }
    bool nonSpecular = false;
    for (const Material& m : scene.materials)
        if (!m.isSpecular() && !m.isBlack()) nonSpecular = true;
    pinhole_ = scene.camera.isPinhole();
    hasDiffuse_ = nonSpecular;
    hittableLight_ = hittableLight;
    for (const Material& m : scene.materials)
        if (m.isSpecular()) hasSpecular_ = true;

    for (int k = 1; k <= maxLength; ++k)
        for (int s = 0; s <= k + 1; ++s) {
            TechniqueInfo info;
            info.st = {s, k + 1 - s};
            int t = info.st.t;
            if (s == 0 && !hittableLight) {
                info.possible = false;
                info.reason = "s=0 needs an eye subpath to hit a light, but every light is a delta (point/directional)";
            } else if (t == 0 && pinhole_) {
                info.possible = false;
                info.reason = "t=0 needs a light subpath to hit the lens, but the camera is a pinhole";
            } else if (s == 1 && t == 1 && onlyDirectional) {
                info.possible = false;
                info.reason = "s=1,t=1 would connect a directional light to the camera: both ends are deltas";
            } else if (!nonSpecular && ((s >= 2 && t >= 1) || (s >= 1 && t >= 2))) {
                info.possible = false;
                info.reason =
                    "the connection needs a non-specular surface vertex, but every surface is purely specular";
            } else if (!connectableLight && s >= 1) {
                info.possible = false;
                info.reason = "no light to sample";
            }
            info.enabled = mask.enabled(s, t);
            infos_.push_back(info);
        }
    // Longest subpaths any active technique needs. Next-event estimation (s = 1,
    // t >= 2) samples its own light vertex: path tracing traces no light subpath.
    mergeMask_.assign(size_t(maxLength) + 1, 0);
    for (int k = 2; k <= maxLength; ++k) mergeMask_[size_t(k)] = mask.mergeEnabled(k);
    for (TechniqueInfo& info : infos_) {
        active_.push_back(info.possible && info.enabled);
        slots_.push_back(active_.back() ? slotCount() : -1);
        info.slot = slots_.back();
        if (info.slot >= 0) {
            slotTechniques_.push_back(info.st);
            if (info.st.s >= 2 || info.st.t <= 1) maxS_ = std::max(maxS_, info.st.s);
            maxT_ = std::max(maxT_, info.st.t);
        }
    }
}

void TechniquePlan::addMergeCells() {
    mergeSlots_.assign(size_t(maxLength_) + 1, -1);
    if (!hasDiffuse_) return;  // merging needs a non-specular vertex
    for (int k = 2; k <= maxLength_; ++k) {
        if (!mergeEnabled(k)) continue;
        mergeSlots_[size_t(k)] = slotCount();
        slotTechniques_.push_back(Technique::mergeCell(k));
    }
}

std::vector<int> TechniquePlan::uncoveredLengths() const {
    std::vector<int> out;
    for (int k = 1; k <= maxLength_; ++k) {
        bool any = mergeSlot(k) >= 0;
        for (int s = 0; s <= k + 1; ++s) any = any || active(s, k + 1 - s);
        if (!any) out.push_back(k);
    }
    return out;
}

}  // namespace pl

namespace pl {
std::vector<std::string> TechniquePlan::uncoveredPathClasses(int maxK) const {
    std::vector<std::string> out;
    maxK = std::min(maxK, maxLength_);
    for (int k = 1; k <= maxK; ++k) {
        const int interior = k - 1;  // vertices x1 .. x_{k-1}
        for (int bits = 0; bits < (1 << interior); ++bits) {
            // bit i set: x_{i+1} is specular (S), else diffuse/glossy (D)
            bool usesS = bits != 0, usesD = bits != (1 << interior) - 1;
            if ((usesS && !hasSpecular_) || (usesD && interior > 0 && !hasDiffuse_)) continue;
            auto specular = [&](int i) { return i >= 1 && i <= interior && ((bits >> (i - 1)) & 1); };
            bool covered = false;
            for (int i = 1; i <= interior && mergeSlot(k) >= 0; ++i) covered = covered || !specular(i);
            for (int j = 0; j <= k + 1 && !covered; ++j) {
                if (!active(j, k + 1 - j)) continue;
                if (j >= 1 && j <= k && (specular(j - 1) || specular(j))) continue;
                covered = true;
            }
            if (covered) continue;
            std::string c = "L";
            for (int i = 1; i <= interior; ++i) c += specular(i) ? " S" : " D";
            out.push_back(c + " E");
        }
    }
    return out;
}
}  // namespace pl
