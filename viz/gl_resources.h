// Small RAII wrappers for the OpenGL 3.3 objects viz/ uses: shader programs,
// textures and framebuffers (every panel draws into one).
#pragma once
#include <epoxy/gl.h>
#include <cstdint>
#include <string>
#include <vector>

namespace pl::viz {

// RGBA8 pixels, row 0 = top.
struct Rgba8Image {
    int width = 0, height = 0;
    std::vector<uint8_t> pixels;  // width * height * 4
    Rgba8Image() = default;
    Rgba8Image(int w, int h) : width(w), height(h), pixels(size_t(w) * h * 4, 0) {}
    const uint8_t* at(int x, int y) const { return &pixels[(size_t(y) * width + x) * 4]; }
    uint8_t* at(int x, int y) { return &pixels[(size_t(y) * width + x) * 4]; }
};

class ShaderProgram {
public:
    // Throws std::runtime_error with the compiler's log on failure.
    ShaderProgram(const char* vertexSource, const char* fragmentSource);
    ~ShaderProgram();
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;
    void use() const { glUseProgram(id_); }
    GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }
    GLuint id() const { return id_; }

private:
    GLuint id_ = 0;
};

class Texture {
public:
    Texture();
    ~Texture();
    Texture(const Texture&) = delete;
    Texture& operator=(const Texture&) = delete;
    void upload(const Rgba8Image& img, bool nearest);
    GLuint id() const { return id_; }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    GLuint id_ = 0;
    int width_ = 0, height_ = 0;
};

// A colour texture (RGBA8) plus a depth buffer to draw a panel into.
class Framebuffer {
public:
    Framebuffer() = default;
    ~Framebuffer();
    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;
    void resize(int width, int height);  // no-op when unchanged
    void bind() const;                   // also sets the viewport
    int width() const { return width_; }
    int height() const { return height_; }
    GLuint texture() const { return color_; }  // GL convention: row 0 = bottom
    GLuint id() const { return fbo_; }         // the framebuffer object
    Rgba8Image read() const;                   // row 0 = top

private:
    GLuint fbo_ = 0, color_ = 0, depth_ = 0;
    int width_ = 0, height_ = 0;
};

// Reads the currently bound framebuffer (row 0 = top).
Rgba8Image readFramebuffer(int width, int height);

// stb_image_write; throws std::runtime_error("FILE: cannot write") on failure.
void writePng(const std::string& path, const Rgba8Image& img);

}  // namespace pl::viz
