#include "image_file.h"
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <stb/stb_image_write.h>
#include <tinyexr.h>
#include "renderer/srgb.h"
#include "rgbe_file.h"

namespace pl {

namespace {
std::string extension(const std::string& path) {
    auto dot = path.find_last_of('.');
    if (dot == std::string::npos) return "";
    std::string e = path.substr(dot + 1);
    for (auto& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
    return e;
}
}  // namespace

void writeImage(const std::string& path, const Image& img, float exposure) {
    const std::string ext = extension(path);
    if (ext == "exr") {
        const char* err = nullptr;
        int rc = SaveEXR(img.rgb.data(), img.width, img.height, 3, 0 /* fp32 */, path.c_str(), &err);
        if (rc != TINYEXR_SUCCESS) {
            std::string msg = err ? err : "cannot write";
            if (err) FreeEXRErrorMessage(err);
            throw std::runtime_error(path + ": " + msg);
        }
    } else if (ext == "hdr") {
        if (!stbi_write_hdr(path.c_str(), img.width, img.height, 3, img.rgb.data()))
            throw std::runtime_error(path + ": cannot write");
    } else if (ext == "png") {
        std::vector<unsigned char> px(img.rgb.size());
        for (size_t i = 0; i < px.size(); ++i)
            px[i] = (unsigned char)std::lround(255.f * srgbEncode(img.rgb[i] * exposure));
        if (!stbi_write_png(path.c_str(), img.width, img.height, 3, px.data(), img.width * 3))
            throw std::runtime_error(path + ": cannot write");
    } else if (ext == "pfm") {
        std::ofstream f(path, std::ios::binary);
        if (!f) throw std::runtime_error(path + ": cannot write");
        f << "PF\n" << img.width << " " << img.height << "\n-1\n";  // little endian, rows bottom to top
        for (int y = img.height - 1; y >= 0; --y)
            f.write(reinterpret_cast<const char*>(&img.rgb[size_t(y) * img.width * 3]),
                    std::streamsize(img.width) * 12);
        if (!f) throw std::runtime_error(path + ": cannot write");
    } else {
        throw std::runtime_error(path + ": unknown image format (use .exr, .pfm, .hdr or .png)");
    }
}

Image readImage(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw std::runtime_error(path + ": no such file");
    const std::string ext = extension(path);
    Image img;
    if (ext == "exr") {
        float* data = nullptr;
        const char* err = nullptr;
        int rc = LoadEXR(&data, &img.width, &img.height, path.c_str(), &err);
        if (rc != TINYEXR_SUCCESS) {
            std::string msg = err ? err : "cannot read";
            if (err) FreeEXRErrorMessage(err);
            throw std::runtime_error(path + ": " + msg);
        }
        img.rgb.resize(size_t(img.width) * img.height * 3);
        for (size_t i = 0; i < size_t(img.width) * img.height; ++i)
            for (int c = 0; c < 3; ++c) img.rgb[i * 3 + c] = data[i * 4 + c];
        free(data);
    } else if (ext == "pfm") {
        std::ifstream f(path, std::ios::binary);
        std::string magic;
        float scale;
        if (!(f >> magic >> img.width >> img.height >> scale) || magic != "PF" || img.width <= 0 || img.height <= 0)
            throw std::runtime_error(path + ": not an RGB PFM file");
        f.get();
        img.rgb.resize(size_t(img.width) * img.height * 3);
        for (int y = img.height - 1; y >= 0; --y)
            f.read(reinterpret_cast<char*>(&img.rgb[size_t(y) * img.width * 3]), std::streamsize(img.width) * 12);
        if (!f) throw std::runtime_error(path + ": truncated PFM file");
    } else if (ext == "hdr") {
        img = readRgbe(path);
    } else {
        throw std::runtime_error(path + ": unknown image format (use .exr, .pfm or .hdr)");
    }
    return img;
}

}  // namespace pl
