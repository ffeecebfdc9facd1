// The lookup tables ps1.1 lights with: the normalization cube map and the falloff volume.
#include "falloff_ramp.hpp"
#include "light_volume.hpp"
#include "normalization_cube.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace sw::render;

namespace {

TEST(NormalizationCube, EveryTexelDecodesToAUnitVectorPointingAtItsFace) {
    const uint32_t size = 16;
    const auto faces = normalizationCubeFaces(size);
    const float axes[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (uint32_t face = 0; face < 6; ++face) {
        ASSERT_EQ(faces[face].size(), size * size * 4u);
        for (uint32_t y = 0; y < size; ++y)
            for (uint32_t x = 0; x < size; ++x) {
                const uint8_t* t = &faces[face][(y * size + x) * 4];
                float v[3], length2 = 0.0f, alongAxis = 0.0f;
                for (int c = 0; c < 3; ++c) {
                    v[c] = t[c] / 255.0f * 2.0f - 1.0f;
                    length2 += v[c] * v[c];
                    alongAxis += v[c] * axes[face][c];
                }
                EXPECT_NEAR(std::sqrt(length2), 1.0f, 0.02f) << "face " << face << " texel " << x << "," << y;
                EXPECT_GT(alongAxis, 0.55f) << "face " << face << " texel " << x << "," << y << " points away from its face";
            }
    }
}

TEST(NormalizationCube, FaceOrientationFollowsVulkan) {
    // +Z face: s grows with +x, t grows with -y (the Vulkan cube map table).
    const auto right = cubeTexelDirection(4, 15, 8, 16);
    const auto down = cubeTexelDirection(4, 8, 15, 16);
    EXPECT_GT(right[0], 0.5f);
    EXPECT_LT(down[1], -0.5f);
}

TEST(LightVolume, FalloffMatchesTheWindowedInverseSquare) {
    const uint32_t size = 32;
    const auto texels = lightVolumeTexels(size);
    ASSERT_EQ(texels.size(), size_t{size} * size * size * 2);
    auto at = [&](uint32_t x, uint32_t y, uint32_t z, int channel = 0) {
        return texels[((size_t{z} * size + y) * size + x) * 2 + channel] / 65535.0f;
    };
    // Next to the centre (the texel centres sit half a texel off it, just past the near
    // distance): almost full.
    EXPECT_GT(at(16, 16, 16), 0.8f);
    EXPECT_GE(at(16, 16, 16), at(20, 16, 16));
    // Beyond the radius (a corner): nothing.
    EXPECT_EQ(at(0, 0, 0), 0.0f);
    // Along an axis: window(u) * near^2 / u^2, decreasing.
    const float near2 = kLightVolumeNearFraction * kLightVolumeNearFraction;
    float previous = 2.0f;
    for (uint32_t x = 17; x < size; ++x) {
        const float u = (static_cast<float>(x) + 0.5f) / size * 2.0f - 1.0f, uy = (16.5f / size) * 2.0f - 1.0f;
        const float u2 = u * u + 2.0f * uy * uy;
        const float expected = std::clamp(1.0f - u2 * u2, 0.0f, 1.0f) * near2 / std::max(u2, near2);
        EXPECT_NEAR(at(x, 16, 16), expected, 2e-5f) << x;
        // The second channel divides by u/near, for a shader whose N.L comes times u.
        const float u1 = std::sqrt(std::max(u2, near2));
        EXPECT_NEAR(at(x, 16, 16, 1), expected * kLightVolumeNearFraction / u1, 2e-5f) << x;
        EXPECT_LE(at(x, 16, 16), previous);
        previous = at(x, 16, 16);
    }
}

TEST(LightVolume, RadiusIsTheRangeOrWhereAnUnlimitedLightFades) {
    EXPECT_FLOAT_EQ(lightPassRadius(8.0f, 100.0f), 8.0f);
    EXPECT_FLOAT_EQ(lightPassRadius(0.0f, 4.0f), 32.0f); // 4 cd at 1/256: sqrt(4 * 256)
}

TEST(FalloffRamp, DarkOutlineThenBandsRisingToFullLight) {
    const std::vector<float> ramp = falloffRampIntensities();
    ASSERT_EQ(ramp.size(), kFalloffRampWidth);
    EXPECT_LT(ramp.front(), 0.03f) << "the left end draws the outline";
    EXPECT_FLOAT_EQ(ramp.back(), 1.0f);
    for (size_t x = 1; x < ramp.size(); ++x) EXPECT_GE(ramp[x], ramp[x - 1]) << "texel " << x;
    // Flat inside each band: the shading shows as bands, not as a gradient.
    for (size_t band = 0; band + 1 < kRampBands.size(); ++band) {
        const float middle = (kRampBands[band].start + kRampBands[band + 1].start) * 0.5f;
        const auto texel = static_cast<size_t>(middle * kFalloffRampWidth);
        EXPECT_NEAR(ramp[texel], kRampBands[band].intensity, 1e-6f) << "band " << band;
    }
}

} // namespace

