// The PathLab window: GLFW, an OpenGL 3.3 core window and Dear ImGui on it,
// owned by one object. The constructor starts GLFW, opens the window, makes
// its context current and starts Dear ImGui with its GLFW and OpenGL 3
// backends; the destructor shuts them down in the reverse order. Whatever
// leaves the scope early - a return, an exception - shuts everything down.
#pragma once
#include <stdexcept>
#include <string>
#include "gui_imgui.h"
#include "gui_style.h"
#include "parse_values.h"

struct GLFWwindow;

namespace pl::app {

// No window can be opened here (no display, no OpenGL 3.3): the reason, in
// words for the one-line notice before the headless fallback.
struct WindowUnavailable : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class GuiWindow {
public:
    // `uiScale` <= 0: the monitor's content scale (clamped to 1..3); the
    // window's size scales it further (gui_style.h).
    // Throws WindowUnavailable, or std::runtime_error when Dear ImGui cannot start.
    GuiWindow(int width, int height, float uiScale);
    GuiWindow(const GuiWindow&) = delete;
    GuiWindow& operator=(const GuiWindow&) = delete;

    bool shouldClose() const;
    void pollEvents();
    void waitEvents(double seconds);  // until an event, at most this long
    void newFrame();                  // the backends' and Dear ImGui's NewFrame
    void swapBuffers();
    void resize(int width, int height);  // the window's size in screen coordinates
    Extent framebufferSize() const;
    // The window must be drawn again in full after an expose or a resize
    // (set by GLFW's refresh callback, cleared once a frame has been drawn).
    bool exposed() const { return exposed_; }
    void clearExposed() { exposed_ = false; }

private:
    // glfwInit / glfwTerminate.
    struct Library {
        Library();
        ~Library();
    };
    // glfwCreateWindow (its context made current) / glfwDestroyWindow.
    struct Window {
        Window(int width, int height);
        ~Window();
        GLFWwindow* handle;
    };
    // ImGui_ImplGlfw_InitForOpenGL / ImGui_ImplGlfw_Shutdown.
    struct GlfwBackend {
        explicit GlfwBackend(GLFWwindow* window);
        ~GlfwBackend();
    };

    // Constructed in this order, destroyed in the reverse one.
    Library library_;
    Window window_;
    ImGuiContextOwner imgui_;
    GlfwBackend platform_;
    ImGuiOpenGl3Backend renderer_;
    UiScaler scaler_;
    bool exposed_ = true;
};

}  // namespace pl::app
