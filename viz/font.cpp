#include "font.h"
#include <fontconfig/fontconfig.h>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#define STB_TRUETYPE_IMPLEMENTATION
#define STBTT_STATIC
#include <stb_truetype.h>

namespace pl::viz {

namespace {
const char* kDebianPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// fontconfig's file for "DejaVu Sans", or "" when it matches another family.
std::string fontconfigFile() {
    FcConfig* config = FcInitLoadConfigAndFonts();
    if (!config) return "";
    std::string out;
    FcPattern* pattern = FcNameParse(reinterpret_cast<const FcChar8*>("DejaVu Sans:style=Book"));
    FcConfigSubstitute(config, pattern, FcMatchPattern);
    FcDefaultSubstitute(pattern);
    FcResult result = FcResultNoMatch;
    if (FcPattern* match = FcFontMatch(config, pattern, &result)) {
        FcChar8 *file = nullptr, *family = nullptr;
        if (FcPatternGetString(match, FC_FILE, 0, &file) == FcResultMatch &&
            FcPatternGetString(match, FC_FAMILY, 0, &family) == FcResultMatch &&
            std::string(reinterpret_cast<const char*>(family)) == "DejaVu Sans")
            out = reinterpret_cast<const char*>(file);
        FcPatternDestroy(match);
    }
    FcPatternDestroy(pattern);
    FcConfigDestroy(config);
    return out;
}
}  // namespace

std::string findFontFile() {
    if (const char* env = std::getenv("PATHLAB_FONT"); env && *env) {
        if (!std::filesystem::is_regular_file(env))
            throw std::runtime_error(std::string("PATHLAB_FONT=") + env + ": no such font file");
        return env;
    }
    if (std::filesystem::is_regular_file(kDebianPath)) return kDebianPath;
    std::string file = fontconfigFile();
    if (!file.empty() && std::filesystem::is_regular_file(file)) return file;
    throw std::runtime_error(std::string("DejaVu Sans not found (not at ") + kDebianPath +
                             ", not known to fontconfig): install fonts-dejavu-core or set PATHLAB_FONT");
}

struct Font::Info {
    stbtt_fontinfo font;
};

Font::Font(const std::string& path) : path_(path), info_(std::make_unique<Info>()) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot read the font");
    data_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    const int offset = stbtt_GetFontOffsetForIndex(data_.data(), 0);
    if (offset < 0 || !stbtt_InitFont(&info_->font, data_.data(), offset))
        throw std::runtime_error(path + ": not a TrueType font");
}

Font::~Font() = default;

const Font& Font::standard() {
    static const Font font(findFontFile());
    return font;
}

std::vector<uint32_t> decodeUtf8(const std::string& s) {
    std::vector<uint32_t> out;
    for (size_t i = 0; i < s.size();) {
        const auto b = static_cast<unsigned char>(s[i]);
        int n = b >= 0xF0 ? 3 : b >= 0xE0 ? 2 : b >= 0xC0 ? 1 : 0;
        uint32_t cp = n == 0 ? b : n == 1 ? (b & 0x1F) : n == 2 ? (b & 0x0F) : (b & 0x07);
        bool ok = i + size_t(n) < s.size();
        for (int j = 1; ok && j <= n; ++j) {
            const auto c = static_cast<unsigned char>(s[i + size_t(j)]);
            ok = (c & 0xC0) == 0x80;
            cp = (cp << 6) | (c & 0x3F);
        }
        if (!ok) {
            out.push_back(b);  // not UTF-8: read the byte as Latin-1
            ++i;
            continue;
        }
        out.push_back(cp);
        i += size_t(n) + 1;
    }
    return out;
}

const Glyph& GlyphAtlas::glyph(uint32_t cp) const {
    if (cp < uint32_t(kFirst) || cp > uint32_t(kLast)) cp = '?';
    return glyphs[cp - kFirst];
}

// Advance widths scale linearly with the pixel height: width = sum of advances * scale.
float Font::width(const std::string& utf8, float pixelHeight) const {
    const float scale = stbtt_ScaleForPixelHeight(&info_->font, pixelHeight);
    float w = 0;
    for (uint32_t cp : decodeUtf8(utf8)) {
        if (cp < uint32_t(GlyphAtlas::kFirst) || cp > uint32_t(GlyphAtlas::kLast)) cp = '?';
        int advance = 0, bearing = 0;
        stbtt_GetCodepointHMetrics(&info_->font, int(cp), &advance, &bearing);
        w += float(advance) * scale;
    }
    return w;
}

float Font::ascent(float pixelHeight) const {
    int ascent = 0, descent = 0, gap = 0;
    stbtt_GetFontVMetrics(&info_->font, &ascent, &descent, &gap);
    return float(ascent) * stbtt_ScaleForPixelHeight(&info_->font, pixelHeight);
}

GlyphAtlas Font::rasterise(float pixelHeight) const {
    GlyphAtlas a;
    a.pixelHeight = pixelHeight;
    a.ascent = ascent(pixelHeight);
    const int count = GlyphAtlas::kLast - GlyphAtlas::kFirst + 1;
    std::vector<stbtt_packedchar> packed(static_cast<size_t>(count));
    // Atlases of growing size until every glyph fits (about 1.2 px^2 per glyph with padding).
    int side = 64;
    while (float(side) * float(side) < 1.4f * float(count) * (pixelHeight + 2.f) * (pixelHeight + 2.f)) side *= 2;
    for (;; side *= 2) {
        a.width = a.height = side;
        a.coverage.assign(size_t(side) * size_t(side), 0);
        stbtt_pack_context pc;
        if (!stbtt_PackBegin(&pc, a.coverage.data(), side, side, 0, 1, nullptr)) throw std::bad_alloc();
        const int ok = stbtt_PackFontRange(&pc, data_.data(), 0, pixelHeight, GlyphAtlas::kFirst, count, packed.data());
        stbtt_PackEnd(&pc);
        if (ok || side >= 8192) break;
    }
    for (int i = 0; i < count; ++i) {
        float x = 0, y = 0;
        stbtt_aligned_quad q;
        stbtt_GetPackedQuad(packed.data(), a.width, a.height, i, &x, &y, &q, 1);
        a.glyphs.push_back({q.x0, q.y0, q.x1, q.y1, q.s0, q.t0, q.s1, q.t1, packed[size_t(i)].xadvance});
    }
    return a;
}

}  // namespace pl::viz
