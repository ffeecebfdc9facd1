#pragma once
// The frame as its passes declare it: the graph, the frame in flight, the view and its
// lights, the draws in view, and the version of each scene-wide resource as the passes
// declared so far leave it. A pass reads the versions it needs and sets the ones it
// writes; it never names the pass that made them.
#include "frame_statistics.hpp"
#include "graph_builder.hpp"
#include "pass_context.hpp"
#include "view.hpp"

#include <functional>
#include <optional>
#include <vector>

namespace sw::render {

struct Draw;

// The scene's depth as a blended draw may sample it: bound read-only to the transparent
// pass and readable as a texture at once.
struct SampledDepth {
    VkImageView view = VK_NULL_HANDLE; // null: the draw said it does not read depth
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkExtent2D extent{0, 0};
};

// A blended draw after the opaque scene and the blood film (particles): what it reads
// is declared on the transparent pass, and it draws inside it.
struct TransparentDraw {
    std::function<void(graph::PassBuilder&)> declare;
    std::function<void(graph::PassContext&, const SampledDepth&)> draw;
    bool readsDepth = false; // samples the scene's depth (ps3.0's soft particles)
};

// The blood field the film shows this frame, as the field's owner leaves it.
struct BloodFilmInput {
    graph::ImageRef display;
    VkExtent2D size{0, 0};
    // Where blood can be (world space): the film draws only the receivers these touch,
    // scissored to them. Null: every visible receiver; empty: no film.
    const std::vector<scene::Bounds>* regions = nullptr;
};

struct FrameState {
    graph::GraphBuilder& graph;
    uint32_t slot = 0; // the frame in flight
    // Of the 3D frame: the output's times the render scale; after the upscale the output's
    // (frame.color too, while frame.depth keeps the scaled size).
    VkExtent2D extent{0, 0};
    View view;
    FrameLighting lighting;
    std::vector<const Draw*> visible; // in the camera's frustum, nearest first
    FrameStatistics& stats;
    graph::ImageRef color;     // the frame so far
    graph::ImageRef depth;     // the scene's depth, as the lit pass leaves it
    graph::ImageRef shadowMap; // the sun's shadow map
    std::optional<BloodFilmInput> bloodFilm;
    std::vector<TransparentDraw> transparent;
    float renderScale = 1.0f; // of the output's size, where the 3D frame and its post effects render
    bool rawSceneColour = false; // the post chain reads the scene colour's raw view (PostEffect::readsRawColour)

    // An image of the 3D frame: `relative` times its size (RenderSettings::renderScale).
    graph::ImageInfo sceneImage(VkFormat format, float relative = 1.0f) const { return {format, relative * renderScale}; }
};

} // namespace sw::render
