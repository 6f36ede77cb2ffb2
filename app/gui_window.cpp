#include "gui_window.h"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <algorithm>

namespace pl::app {

namespace {

// GLFW's description of its last error ("" when there was none).
std::string glfwErrorText() {
    const char* text = nullptr;
    glfwGetError(&text);
    return text ? text : "";
}

// The monitor's content scale (clamped to 1..3) unless the command line set one.
float uiScaleFor(GLFWwindow* window, float requested) {
    if (requested > 0.f) return requested;
    float sx = 1.f, sy = 1.f;
    glfwGetWindowContentScale(window, &sx, &sy);
    return std::clamp(sx, 1.f, 3.f);
}

}  // namespace

GuiWindow::Library::Library() {
    if (!glfwInit()) throw WindowUnavailable("cannot open the display (" + glfwErrorText() + ")");
}

GuiWindow::Library::~Library() { glfwTerminate(); }

GuiWindow::Window::Window(int width, int height) {
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    handle = glfwCreateWindow(width, height, "PathLab", nullptr, nullptr);
    if (!handle) throw WindowUnavailable("cannot create an OpenGL 3.3 window (" + glfwErrorText() + ")");
    glfwMakeContextCurrent(handle);
    glfwSwapInterval(1);
}

GuiWindow::Window::~Window() { glfwDestroyWindow(handle); }

GuiWindow::GlfwBackend::GlfwBackend(GLFWwindow* window) { ImGui_ImplGlfw_InitForOpenGL(window, true); }

GuiWindow::GlfwBackend::~GlfwBackend() { ImGui_ImplGlfw_Shutdown(); }

GuiWindow::GuiWindow(int width, int height, float uiScale)
    : window_(width, height),
      imgui_(uiScaleFor(window_.handle, uiScale)),
      platform_(window_.handle),
      scaler_(uiScaleFor(window_.handle, uiScale)) {
    glfwSetWindowUserPointer(window_.handle, this);
    glfwSetWindowRefreshCallback(
        window_.handle, [](GLFWwindow* w) { static_cast<GuiWindow*>(glfwGetWindowUserPointer(w))->exposed_ = true; });
}

bool GuiWindow::shouldClose() const { return glfwWindowShouldClose(window_.handle); }

void GuiWindow::pollEvents() { glfwPollEvents(); }

void GuiWindow::waitEvents(double seconds) { glfwWaitEventsTimeout(seconds); }

void GuiWindow::newFrame() {
    int w = 0, h = 0;
    glfwGetWindowSize(window_.handle, &w, &h);
    scaler_.update(float(w), float(h), true);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
}

void GuiWindow::swapBuffers() { glfwSwapBuffers(window_.handle); }

void GuiWindow::resize(int width, int height) { glfwSetWindowSize(window_.handle, width, height); }

Extent GuiWindow::framebufferSize() const {
    Extent e;
    glfwGetFramebufferSize(window_.handle, &e.width, &e.height);
    return e;
}

}  // namespace pl::app
