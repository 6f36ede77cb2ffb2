// An OpenGL 3.3 core context without a window, for tests, `pathlab screenshot`
// and the no-display fallback: EGL on Mesa's surfaceless platform (rendering
// goes into framebuffer objects, there is no default framebuffer).
#pragma once
#include <string>

namespace pl::viz {

class HeadlessContext {
public:
    // Creates the context and makes it current on this thread. Throws
    // std::runtime_error with a one-line reason when no context can be made.
    HeadlessContext();
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    void makeCurrent();
    const std::string& description() const { return description_; }  // platform, GL version, renderer

private:
    void* display_ = nullptr;
    void* context_ = nullptr;
    std::string description_;
};

}  // namespace pl::viz
