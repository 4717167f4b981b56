#include "overlay.h"

#include <algorithm>
#include <string>

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include "util/error.h"
#include "vk/check.h"
#include "vk/commands.h"

namespace obscura::view {
namespace {

void checkImGuiVulkan(VkResult result) {
    if (result != VK_SUCCESS) throwVulkanError("ImGui Vulkan backend", result, __FILE__, __LINE__);
}

} // namespace

Overlay::Overlay(VulkanContext& ctx, CommandRunner& runner, GLFWwindow* window, VkRenderPass pass, uint32_t minImageCount,
                 uint32_t imageCount) {
    VkDevice device = ctx.device();
    // ImGui's Vulkan backend allocates one combined image sampler (the font atlas) and frees it.
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 4};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    poolInfo.maxSets = 4;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &size;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VK_CHECK(vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool));
    pool_ = Unique<VkDescriptorPool>(pool, [device](VkDescriptorPool p) { vkDestroyDescriptorPool(device, p, nullptr); });

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr; // no imgui.ini next to the user's files
    ImGui::StyleColorsDark();
    ImGui::GetStyle().Alpha = 0.92f;
    if (!ImGui_ImplGlfw_InitForVulkan(window, true)) throw DeviceError("ImGui_ImplGlfw_InitForVulkan failed");

    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = ctx.instance();
    info.PhysicalDevice = ctx.physicalDevice();
    info.Device = device;
    info.QueueFamily = ctx.queueFamily();
    info.Queue = ctx.queue();
    info.DescriptorPool = pool;
    info.Subpass = 0;
    info.MinImageCount = std::max(minImageCount, 2u);
    info.ImageCount = std::max(imageCount, info.MinImageCount);
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.CheckVkResultFn = checkImGuiVulkan;
    if (!ImGui_ImplVulkan_Init(&info, pass)) throw DeviceError("ImGui_ImplVulkan_Init failed");
    runner.run([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
}

Overlay::~Overlay() {
    ImGui_ImplVulkan_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void Overlay::setMinImageCount(uint32_t count) { ImGui_ImplVulkan_SetMinImageCount(std::max(count, 2u)); }

bool Overlay::wantsMouse() const { return visible_ && ImGui::GetIO().WantCaptureMouse; }
bool Overlay::wantsKeyboard() const { return visible_ && ImGui::GetIO().WantCaptureKeyboard; }

void Overlay::build(const OverlayContent& c) {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    if (visible_) {
        ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
        ImGui::SetNextWindowBgAlpha(0.75f);
        ImGui::Begin("obscura-view", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
        ImGui::Text("%.2f ms/frame  %.1f fps", c.frameMs, c.fps);
        const char* copy = c.present.blitted ? "blit" : "copy";
        ImGui::Text("renderFrame %.2f ms, overlay + %s + present %.2f ms", c.renderMs, copy, c.presentMs);
        ImGui::Text("  of renderFrame (device): maps %.2f ms (%d rebuilt), scene %.2f ms, rest %.2f ms", c.mapsMs, c.mapBuilds,
                    c.sceneMs, std::max(0.0, c.renderMs - c.mapsMs - c.sceneMs));
        // The presenter's split (its path is named in the status below), a line per "; " part
        // to keep the window narrow; the rest is ImGui's UI and the recording.
        std::string split = "  of presenting: " + c.presentSplit;
        for (size_t at = split.find("; "); at != std::string::npos; at = split.find("; ", at)) split.replace(at, 2, "\n    ");
        ImGui::TextUnformatted(split.c_str());
        ImGui::TextUnformatted(c.device.c_str());
        ImGui::TextUnformatted(c.status.c_str());
        // Closed at first: open, its long pipeline lines widen the window over most of the
        // picture, and llvmpipe pays for every blended glyph and pixel of it each frame.
        if (ImGui::CollapsingHeader("render plan")) ImGui::TextUnformatted(c.plan.c_str());
        if (ImGui::CollapsingHeader("effects (key: state)", ImGuiTreeNodeFlags_DefaultOpen))
            ImGui::TextUnformatted(c.toggles.c_str());
        if (ImGui::CollapsingHeader("keys")) ImGui::TextUnformatted(c.help.c_str());
        ImGui::End();
    }
    ImGui::Render();
    built_ = true;
}

void Overlay::draw(VkCommandBuffer cmd) {
    if (!built_) return;
    ImDrawData* data = ImGui::GetDrawData();
    if (data && data->CmdListsCount > 0) ImGui_ImplVulkan_RenderDrawData(data, cmd);
}

} // namespace obscura::view
