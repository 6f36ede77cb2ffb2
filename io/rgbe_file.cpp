// Reading Radiance .hdr files (RGBE: three 8-bit mantissas sharing one
// exponent byte; Ward, Graphics Gems II). A writer truncates each mantissa,
// v in [m, m + 1) 2^(e-136), so a reader decodes at the middle of that step,
// (m + 0.5) 2^(e-136), as Radiance's own colr_color() does: the error is then
// at most half a step instead of a whole one (stb_image decodes at m).
#include "rgbe_file.h"
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace pl {

namespace {

// One scanline of `width` RGBE pixels: flat, or run-length encoded per channel.
void readScanline(std::istream& f, int width, std::vector<unsigned char>& rgbe, const std::string& path) {
    rgbe.assign(size_t(width) * 4, 0);
    unsigned char head[4];
    if (!f.read(reinterpret_cast<char*>(head), 4)) throw std::runtime_error(path + ": truncated .hdr file");
    const bool rle = width >= 8 && width < 32768 && head[0] == 2 && head[1] == 2 && (head[2] << 8 | head[3]) == width;
    if (!rle) {
        std::copy(head, head + 4, rgbe.begin());
        if (!f.read(reinterpret_cast<char*>(rgbe.data() + 4), std::streamsize(width - 1) * 4))
            throw std::runtime_error(path + ": truncated .hdr file");
        return;
    }
    for (int c = 0; c < 4; ++c)
        for (int x = 0; x < width;) {
            const int count = f.get();
            if (count <= 0) throw std::runtime_error(path + ": bad run-length data in .hdr file");
            const bool run = count > 128;
            const int n = run ? count - 128 : count;
            if (x + n > width) throw std::runtime_error(path + ": bad run-length data in .hdr file");
            const int value = run ? f.get() : 0;
            for (int i = 0; i < n; ++i, ++x) rgbe[size_t(x) * 4 + c] = (unsigned char)(run ? value : f.get());
            if (!f) throw std::runtime_error(path + ": truncated .hdr file");
        }
}

}  // namespace

Image readRgbe(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    std::string line;
    if (!std::getline(f, line) || line.rfind("#?", 0) != 0)
        throw std::runtime_error(path + ": not a Radiance .hdr file");
    while (std::getline(f, line) && !line.empty())
        if (line.rfind("FORMAT=", 0) == 0 && line != "FORMAT=32-bit_rle_rgbe")
            throw std::runtime_error(path + ": " + line + " is not supported (only 32-bit_rle_rgbe)");
    Image img;
    char y[3] = {}, x[3] = {};
    if (!std::getline(f, line) || std::sscanf(line.c_str(), "%2s %d %2s %d", y, &img.height, x, &img.width) != 4 ||
        std::string(y) != "-Y" || std::string(x) != "+X" || img.width <= 0 || img.height <= 0)
        throw std::runtime_error(path + ": unsupported .hdr resolution line '" + line + "' (want -Y H +X W)");
    img.rgb.resize(size_t(img.width) * img.height * 3);
    std::vector<unsigned char> rgbe;
    for (int row = 0; row < img.height; ++row) {
        readScanline(f, img.width, rgbe, path);
        for (int i = 0; i < img.width; ++i) {
            const unsigned char* p = &rgbe[size_t(i) * 4];
            const float scale = p[3] ? std::ldexp(1.f, int(p[3]) - 136) : 0.f;  // 2^(e - 128 - 8)
            for (int c = 0; c < 3; ++c)
                img.rgb[(size_t(row) * img.width + i) * 3 + c] = p[3] ? (float(p[c]) + 0.5f) * scale : 0.f;
        }
    }
    return img;
}

}  // namespace pl
