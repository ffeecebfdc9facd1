// Descriptor sets freed with their pool leave no debug name behind: lavapipe and the
// validation layer keep a set's name until told, and a pool never tells them for what it
// frees (command buffers' names do go with their pool). Every presentation the game built
// left about 1.3 KiB of names that way, most of the heap's growth over a 100,000-frame
// soak (docs/reliability.md).
#include "../malloc_replaced.hpp"
#include "context.hpp"
#include "single_set.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace sw::vk {
namespace {

#if defined(__GLIBC__) && !defined(SW_MALLOC_REPLACED)

double heapInUseKib() {
    malloc_trim(0);
    const struct mallinfo2 info = mallinfo2();
    return static_cast<double>(info.uordblks + info.hblkhd) / 1024.0;
}

// What the heap kept per call of `make`, after a warm-up.
double keptPerCallKib(int calls, const std::function<void()>& make) {
    for (int i = 0; i < 20; ++i) make();
    const double before = heapInUseKib();
    for (int i = 0; i < calls; ++i) make();
    return (heapInUseKib() - before) / calls;
}

class PoolChildrenNames : public ::testing::TestWithParam<bool> {};

TEST_P(PoolChildrenNames, NamedSetsFreedWithTheirPoolLeaveNoNameBehind) {
    ContextOptions options;
    options.validation = GetParam();
    Context context(options);
    const VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
                                               nullptr};
    const VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, 4};
    const std::string name(240, 'n');
    constexpr uint32_t kCopies = 16;
    const double kept = keptPerCallKib(1000, [&] { const SingleSet set(context, {&binding, 1}, push, name.c_str(), {}, kCopies); });
    // Each copy's name kept would be kCopies * 240 bytes and more a call: under a tenth is none.
    EXPECT_LT(kept, kCopies * 0.24 / 10.0) << "KiB kept per set of " << kCopies << " named copies";
    EXPECT_EQ(context.validationMessages(), 0);
}

// A set made over another forgets the old sets' names while their pool still exists: a
// name given to a freed handle is a validation error (and, without the layer, the driver
// reading freed memory).
TEST(PooledSets, ASetMadeOverAnotherForgetsItsNamesFirst) {
    Context context(ContextOptions{.validation = true});
    const VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
                                               nullptr};
    const VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, 4};
    SingleSet set(context, {&binding, 1}, push, "first", {}, 3);
    set = SingleSet(context, {&binding, 1}, push, "second", {}, 3);
    SingleSet moved(std::move(set));
    EXPECT_EQ(context.validationMessages(), 0);
}

INSTANTIATE_TEST_SUITE_P(Layer, PoolChildrenNames, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& layer) { return layer.param ? "Validated" : "Plain"; });

// The one-shot commands reuse one command buffer: allocating one for every run (as they
// once did) left about 3 KiB in the validation layer each time, for every pass set-up and
// readback of every presentation.
TEST(OneShotCommands, ManyRunsKeepNothingInTheLayer) {
    Context context(ContextOptions{.validation = true});
    int runs = 0;
    const double kept = keptPerCallKib(1000, [&] { context.commands().run([&](VkCommandBuffer) { ++runs; }); });
    EXPECT_EQ(runs, 1020);
    EXPECT_LT(kept, 0.3) << "KiB kept per run";
    EXPECT_EQ(context.validationMessages(), 0);
}

#endif

} // namespace
} // namespace sw::vk
