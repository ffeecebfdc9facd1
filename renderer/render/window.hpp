#pragma once
// The windowed presentation path through GLFW. Nothing here runs on the headless path:
// GLFW 3.3 has no null platform and would fail without a display.
#include <vulkan/vulkan.h>

#include <array>
#include <string>
#include <vector>

struct GLFWwindow;

namespace sw::render {

// True when an X11 or Wayland display is named in the environment (GLFW is not touched).
bool displayAvailable();

// A gamepad in GLFW's standard layout (GLFW_GAMEPAD_BUTTON_* and GLFW_GAMEPAD_AXIS_* index these).
struct GamepadSnapshot {
    bool connected = false;
    std::array<bool, 15> buttons{};
    std::array<float, 6> axes{}; // sticks -1 to 1 (y down), triggers -1 (released) to 1
};

class WindowSystem {
public:
    WindowSystem();  // glfwInit; throws with GLFW's message when it fails
    ~WindowSystem(); // glfwTerminate
    WindowSystem(const WindowSystem&) = delete;
    WindowSystem& operator=(const WindowSystem&) = delete;
    std::vector<const char*> requiredInstanceExtensions() const;
    void poll() const;
    void waitEvents() const;
    // The first joystick with a gamepad mapping, or a snapshot with connected = false.
    GamepadSnapshot gamepad() const;
};

class Window {
public:
    Window(VkInstance instance, uint32_t width, uint32_t height, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    VkSurfaceKHR surface() const { return surface_; }
    VkExtent2D framebufferSize() const;
    bool shouldClose() const;
    void requestSize(uint32_t width, uint32_t height);
    // Minimised by the window manager, or hidden by us: nothing of it can be seen. Kept
    // from GLFW's callback and our own calls, so asking costs no trip to the server.
    bool minimised() const { return iconified_ || hidden_; }
    void hide();
    void show();
    // True once after the framebuffer changed size.
    bool takeResized();
    // Input state, by GLFW key and mouse-button codes; the cursor in framebuffer pixels.
    bool keyDown(int key) const;
    bool mouseButtonDown(int button) const;
    void cursor(double& x, double& y) const;
    void requestClose();

private:
    static void onFramebufferSize(GLFWwindow* window, int width, int height);
    static void onIconify(GLFWwindow* window, int iconified);
    VkInstance instance_;
    GLFWwindow* window_ = nullptr;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    bool resized_ = false;
    bool iconified_ = false, hidden_ = false;
};

} // namespace sw::render
