// The cached shadow of what never moves: a crate moved across frames, with only the
// tiles it touched restored from the cache each time, ends with exactly the image of a
// renderer that drew the crate at its last place from the start (no trail, no hole).
#include "context.hpp"
#include "headless.hpp"
#include "shader_library.hpp"
#include "test_gpu.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <filesystem>

namespace fs = std::filesystem;

namespace {

glm::mat4 crateAt(float x) { return glm::translate(glm::mat4(1.0f), glm::vec3(x, 0.75f, 0.5f)); }

} // namespace

TEST(ShadowCache, MovingCasterLeavesNoTrail) {
    const sw::scene::Scene scene = sw::scene::loadGltf((fs::path(SW_SOURCE_DIR) / "assets" / "scenes" / "courtyard.gltf").string());
    const int crate = scene.findNode("crate A");
    ASSERT_GE(crate, 0);
    sw::render::test::TestGpu gpu;
    auto& context = gpu.context;
    auto& shaders = gpu.shaders;
    sw::render::RenderSettings rendererOptions;
    rendererOptions.width = 320;
    rendererOptions.height = 240;

    sw::render::RenderWorld movingWorld(scene);

    sw::render::SceneRenderer moving(context, shaders, movingWorld, rendererOptions);
    sw::render::HeadlessPresenter presenter(context, moving.outputExtent(), moving.framesInFlight());
    std::optional<sw::render::Rgba8Image> last;
    uint32_t partialFrames = 0;
    // Frame 0 leaves the crate where the scene has it (no change for the world); frame 1
    // moves it, which makes it a moving caster and the rest a cache; later frames reuse that.
    for (int frame = 0; frame <= 12; ++frame) {
        movingWorld.setNodeWorld(crate, crateAt(-2.5f + 0.4f * static_cast<float>(frame)));
        last = presenter.frame(moving, frame == 12);
        const auto& stats = moving.statistics();
        if (frame > 1) {
            EXPECT_TRUE(stats.staticShadowsReused) << "frame " << frame;
            if (stats.shadowTilesCopied < 32 * 32) ++partialFrames;
        }
    }
    presenter.waitIdle();
    EXPECT_GT(partialFrames, 9u) << "frames after the first restore only the tiles the crate touched";

    sw::render::RenderWorld freshWorld(scene);

    sw::render::SceneRenderer fresh(context, shaders, freshWorld, rendererOptions);
    freshWorld.setNodeWorld(crate, crateAt(-2.5f + 0.4f * 12.0f));
    const auto direct = sw::render::renderHeadless(context, fresh, 1);
    ASSERT_TRUE(last.has_value());
    EXPECT_EQ(last->pixels, direct.image.pixels) << "the incrementally restored shadow map differs from a fresh one";
    EXPECT_EQ(context.validationMessages(), 0);
}
