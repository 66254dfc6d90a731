// Opening the window: an OpenGL 3.3 core context with 4x multisampling, the GL
// functions through glad, Dear ImGui with a readable font and a calm dark theme.
#include "app/window/viewer.h"

#include <cstdio>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include "app/window/detail/viewer_app.h"
#include "planning/pipeline/exit_codes.h"
#include "render/gl_loader.h"

namespace platefit {
namespace {

void onDrop(GLFWwindow* window, int count, const char** paths)
{
    if (count > 0) {
        static_cast<ViewerApp*>(glfwGetWindowUserPointer(window))->events().dropped(paths[0]);
    }
}

void styleUi(float scale)
{
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr; // the layout is fixed; nothing to remember
    const char* font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
    if (std::FILE* f = std::fopen(font, "rb")) {
        std::fclose(f);
        // Latin-1 and the dashes of General Punctuation ("bars 1–7" in a verdict).
        static constexpr ImWchar kGlyphs[] = {0x0020, 0x00FF, 0x2010, 0x2027, 0};
        io.Fonts->AddFontFromFileTTF(font, 15.0f * scale, nullptr, kGlyphs);
    } else {
        io.Fonts->AddFontDefault();
    }
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 0.0f;
    style.FrameRounding = 3.0f;
    style.GrabRounding = 3.0f;
    style.WindowBorderSize = 0.0f;
    style.FramePadding = ImVec2(7, 3);
    style.ItemSpacing = ImVec2(8, 4);
    style.WindowPadding = ImVec2(12, 10);
    ImVec4* c = style.Colors;
    c[ImGuiCol_WindowBg] = ImVec4(0.13f, 0.14f, 0.16f, 1.0f);
    c[ImGuiCol_PopupBg] = ImVec4(0.15f, 0.16f, 0.18f, 1.0f);
    c[ImGuiCol_FrameBg] = ImVec4(0.20f, 0.22f, 0.25f, 1.0f);
    c[ImGuiCol_FrameBgHovered] = ImVec4(0.26f, 0.29f, 0.33f, 1.0f);
    c[ImGuiCol_Button] = ImVec4(0.22f, 0.25f, 0.29f, 1.0f);
    c[ImGuiCol_ButtonHovered] = ImVec4(0.30f, 0.35f, 0.41f, 1.0f);
    c[ImGuiCol_ButtonActive] = ImVec4(0.72f, 0.55f, 0.20f, 1.0f);
    c[ImGuiCol_Header] = ImVec4(0.24f, 0.27f, 0.31f, 1.0f);
    c[ImGuiCol_HeaderHovered] = ImVec4(0.32f, 0.36f, 0.42f, 1.0f);
    c[ImGuiCol_HeaderActive] = ImVec4(0.72f, 0.55f, 0.20f, 1.0f);
    c[ImGuiCol_CheckMark] = ImVec4(0.96f, 0.74f, 0.22f, 1.0f);
    c[ImGuiCol_SliderGrab] = ImVec4(0.96f, 0.74f, 0.22f, 1.0f);
    c[ImGuiCol_Separator] = ImVec4(0.28f, 0.30f, 0.34f, 1.0f);
    c[ImGuiCol_Text] = ImVec4(0.90f, 0.91f, 0.92f, 1.0f);
    c[ImGuiCol_TextDisabled] = ImVec4(0.55f, 0.58f, 0.62f, 1.0f);
}

// ImGui 1.86 samples key state once per frame, so a press and release within
// one (slow, software-rendered) frame would be lost: shortcuts are taken from
// the event itself, and ImGui still gets every key.
void onKey(GLFWwindow* window, int key, int scancode, int action, int mods)
{
    ImGui_ImplGlfw_KeyCallback(window, key, scancode, action, mods);
    if (action == GLFW_PRESS) {
        static_cast<ViewerApp*>(glfwGetWindowUserPointer(window))->events().keyPressed(key, mods);
    }
}

// The same for clicks: two presses within one frame are one click to ImGui,
// and a double-click needs a frame that sees the button up between them, so the
// viewer tells a double-click from the presses themselves.
void onMouseButton(GLFWwindow* window, int button, int action, int mods)
{
    ImGui_ImplGlfw_MouseButtonCallback(window, button, action, mods);
    if (action == GLFW_PRESS && button == GLFW_MOUSE_BUTTON_LEFT) {
        glm::dvec2 at;
        glfwGetCursorPos(window, &at.x, &at.y);
        static_cast<ViewerApp*>(glfwGetWindowUserPointer(window))
            ->events()
            .leftPressed(glm::vec2(at), glfwGetTime());
    }
}

} // namespace

int runViewer(const ViewerOptions& options)
{
#ifdef __GLIBC__
    // llvmpipe allocates and frees large buffers for every draw; with glibc's
    // defaults they go back to the OS each frame (mmap, trim) and come back as
    // page faults, which doubled the frame time of a 100,000-triangle skull.
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
    if (!glfwInit()) {
        std::fputs("platefit: cannot open a window (no display?); the subcommands run without one\n", stderr);
        return 1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    // The 3D view is multisampled in its own offscreen target; the window holds
    // only that image and the 2D panels (which ImGui anti-aliases itself).
    glfwWindowHint(GLFW_SAMPLES, 0);
    GLFWwindow* window = glfwCreateWindow(options.size.x, options.size.y, "platefit", nullptr, nullptr);
    if (window == nullptr) {
        std::fputs("platefit: cannot create an OpenGL 3.3 core window\n", stderr);
        glfwTerminate();
        return 1;
    }
    glm::ivec2 framebuffer;
    glfwGetFramebufferSize(window, &framebuffer.x, &framebuffer.y);
    if (framebuffer != options.size && framebuffer.x > 0 && framebuffer.y > 0) {
        // A high-DPI screen scales the window: --size is the framebuffer's (the screenshot's) size.
        glfwSetWindowSize(window, options.size.x * options.size.x / framebuffer.x,
                          options.size.y * options.size.y / framebuffer.y);
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(options.frames > 0 ? 0 : 1); // a benchmark must not wait for vsync
    int code = 1;
    {
        auto catalog = Catalog::builtin();
        Status gl = loadGl(glfwGetProcAddress);
        auto renderer =
            gl ? SceneRenderer::create() : Expected<std::unique_ptr<SceneRenderer>>(fail(gl.error()));
        if (!catalog || !renderer) {
            std::fprintf(stderr, "platefit: %s\n", (!catalog ? catalog.error() : renderer.error()).c_str());
        } else {
            IMGUI_CHECKVERSION();
            ImGui::CreateContext();
            float xscale = 1.0f, yscale = 1.0f;
            glfwGetWindowContentScale(window, &xscale, &yscale);
            styleUi(xscale);
            ImGui_ImplGlfw_InitForOpenGL(window, true);
            ImGui_ImplOpenGL3_Init("#version 330 core");
            {
                ViewerApp app(window, std::make_shared<const Catalog>(std::move(*catalog)),
                              std::move(*renderer));
                glfwSetWindowUserPointer(window, &app);
                glfwSetDropCallback(window, onDrop);
                glfwSetKeyCallback(window, onKey);
                glfwSetMouseButtonCallback(window, onMouseButton);
                code = app.start(options) ? app.run(options) : ExitBadInput;
                glfwSetMouseButtonCallback(window, ImGui_ImplGlfw_MouseButtonCallback);
                glfwSetKeyCallback(window, ImGui_ImplGlfw_KeyCallback);
                glfwSetDropCallback(window, nullptr);
            }
            ImGui_ImplOpenGL3_Shutdown();
            ImGui_ImplGlfw_Shutdown();
            ImGui::DestroyContext();
        }
    } // everything holding GL objects is gone before the context
    glfwDestroyWindow(window);
    glfwTerminate();
    return code;
}

} // namespace platefit
