// The TrueType font viz/ draws its text with (DejaVu Sans, fonts-dejavu-core),
// read with stb_truetype. A Font knows the glyph metrics at any pixel height
// (for layouts, no GL needed) and rasterises anti-aliased glyph atlases
// (coverage in alpha) that Canvas uploads once per text size.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pl::viz {

// The font file: $PATHLAB_FONT if set, else DejaVu Sans where Debian installs
// it, else what fontconfig finds for "DejaVu Sans". Throws std::runtime_error
// with one line naming what was tried when there is none.
std::string findFontFile();

// One glyph of an atlas: its quad relative to the pen on the baseline, its
// texture coordinates and the pen's advance, in pixels.
struct Glyph {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    float u0 = 0, v0 = 0, u1 = 0, v1 = 0;
    float advance = 0;
};

// The printable ASCII and Latin-1 glyphs rasterised at one pixel height.
struct GlyphAtlas {
    float pixelHeight = 0, ascent = 0;  // ascent: from the text's top to its baseline
    int width = 0, height = 0;
    std::vector<uint8_t> coverage;  // width * height, row 0 = top
    std::vector<Glyph> glyphs;      // by codepoint - kFirst
    static constexpr int kFirst = 32, kLast = 255;
    const Glyph& glyph(uint32_t codepoint) const;  // '?' for codepoints outside the atlas
};

class Font {
public:
    // Throws std::runtime_error("FILE: reason").
    explicit Font(const std::string& path);
    ~Font();
    Font(const Font&) = delete;
    Font& operator=(const Font&) = delete;

    // The process's font (findFontFile()), read on first use. Like a table of
    // constants it never changes once read.
    static const Font& standard();

    const std::string& path() const { return path_; }
    // Text height = ascender to descender = pixelHeight.
    float width(const std::string& utf8, float pixelHeight) const;
    float ascent(float pixelHeight) const;
    GlyphAtlas rasterise(float pixelHeight) const;

private:
    struct Info;
    std::string path_;
    std::vector<unsigned char> data_;
    std::unique_ptr<Info> info_;
};

// The codepoints of a UTF-8 string (invalid bytes read as Latin-1).
std::vector<uint32_t> decodeUtf8(const std::string& s);

}  // namespace pl::viz
