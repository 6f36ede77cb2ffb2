// An OpenGL 3.3 core context without a window, for tests, `pathlab screenshot`
// and the no-display fallback. Two backends, both Mesa (llvmpipe without a GPU):
//   - EGL (headless_egl.cpp): Mesa's surfaceless platform, else the first EGL
//     device, else the default EGL display;
//   - OSMesa (headless_osmesa.cpp): Mesa's off-screen library, where EGL is
//     missing or fails. libepoxy cannot resolve functions there, so the GL
//     functions PathLab calls are listed in gl_entry_points.h and filled in
//     from OSMesaGetProcAddress.
// Either way there is no usable default framebuffer: everything draws into
// framebuffer objects. PATHLAB_GL=egl or PATHLAB_GL=osmesa forces a backend;
// unset (or empty), EGL is tried first, then OSMesa.
// One HeadlessContext at a time: under OSMesa it owns libepoxy's dispatch
// pointers until it is destroyed (then they are put back).
#pragma once
#include <memory>
#include <optional>
#include <string>

namespace pl::viz {

enum class GlBackend { Egl, OSMesa };
const char* backendName(GlBackend b);  // "EGL", "OSMesa"

// The backend PATHLAB_GL asks for; nullopt when unset or empty. Throws
// std::runtime_error("PATHLAB_GL='x': ...") for any other value.
std::optional<GlBackend> requestedGlBackend();

class HeadlessContext {
public:
    // Creates the context (PATHLAB_GL's backend, else EGL then OSMesa) and makes
    // it current on this thread. Throws std::runtime_error with a one-line
    // reason when no context can be made.
    HeadlessContext();
    // Only this backend, whatever PATHLAB_GL says.
    explicit HeadlessContext(GlBackend backend);
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    void makeCurrent();
    GlBackend backend() const { return backend_; }
    // Backend and platform, GL version, renderer:
    // "EGL surfaceless, OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (...)".
    const std::string& description() const { return description_; }

    // One backend's context, current on this thread from its creation on.
    class Platform {
    public:
        virtual ~Platform() = default;
        virtual void makeCurrent() = 0;
        virtual std::string name() const = 0;  // "EGL surfaceless", "OSMesa", ...
    };

private:
    GlBackend backend_ = GlBackend::Egl;
    std::unique_ptr<Platform> platform_;
    std::string description_;
};

namespace detail {
// Each throws std::runtime_error with a one-line reason (no "no headless
// OpenGL" prefix: HeadlessContext adds it).
std::unique_ptr<HeadlessContext::Platform> createEglPlatform();     // headless_egl.cpp
std::unique_ptr<HeadlessContext::Platform> createOSMesaPlatform();  // headless_osmesa.cpp
}  // namespace detail

}  // namespace pl::viz
