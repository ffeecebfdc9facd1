#include "perceptual_error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sw::render {
namespace {

// FLIP's constants (the paper's section 4): the colour error is HyAB distance to the
// power 0.7, mapped so that 40% of the largest distance (pure green to pure blue) reads
// 0.95; the feature error is the larger edge or point difference over sqrt(2), to the 0.5.
constexpr double kPixelsPerDegree = 67.0; // a 0.7 m wide 4K monitor seen from 0.7 m, FLIP's default
constexpr float kColourExponent = 0.7f;
constexpr float kColourBreak = 0.4f, kColourBreakValue = 0.95f;
constexpr float kFeatureExponent = 0.5f;
// Spatial filter widths in degrees of visual angle: FLIP's contrast sensitivity functions
// as Gaussians exp(-pi^2 x^2 / b), b = 0.0047 (luminance), 0.0053 (red-green) and a mix
// of 0.04 and 0.025 weighted 34.1 : 13.5 (blue-yellow), whose variance is b / (2 pi^2).
constexpr double kSpreadLuminance = 0.0047, kSpreadRedGreen = 0.0053;
constexpr double kSpreadBlueYellow = (34.1 * 0.04 + 13.5 * 0.025) / (34.1 + 13.5);
// Edges and points: derivatives of a Gaussian half of 0.082 degrees wide.
constexpr double kFeatureWidthDegrees = 0.082;

constexpr double kPi = 3.14159265358979323846;

double sigmaPixels(double spread) { return std::sqrt(spread / (2.0 * kPi * kPi)) * kPixelsPerDegree; }

// Derivative order 0: the Gaussian, summing to 1. Orders 1 and 2: its derivatives, with
// the positive weights summing to 1 and the negative ones to -1, so a unit step or line
// reads 1 whatever the width.
std::vector<float> gaussianKernel(double sigma, int order) {
    const int radius = static_cast<int>(std::ceil(3.0 * sigma));
    std::vector<double> weights;
    for (int x = -radius; x <= radius; ++x) {
        const double g = std::exp(-0.5 * x * x / (sigma * sigma));
        weights.push_back(order == 0 ? g : order == 1 ? -x * g : (x * x / (sigma * sigma) - 1.0) * g);
    }
    double positive = 0.0, negative = 0.0;
    for (double w : weights) (w > 0 ? positive : negative) += w;
    std::vector<float> kernel;
    for (double w : weights) kernel.push_back(static_cast<float>(order == 0 ? w / positive : w > 0 ? w / positive : w / -negative));
    return kernel;
}

// One separable pass, clamping at the borders: along x when `horizontal`, else along y.
std::vector<float> convolve(const std::vector<float>& plane, uint32_t width, uint32_t height, const std::vector<float>& kernel,
                            bool horizontal) {
    std::vector<float> out(plane.size());
    const int radius = static_cast<int>(kernel.size() / 2);
    const int w = static_cast<int>(width), h = static_cast<int>(height);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float sum = 0.0f;
            for (int k = -radius; k <= radius; ++k) {
                const int sx = horizontal ? std::clamp(x + k, 0, w - 1) : x;
                const int sy = horizontal ? y : std::clamp(y + k, 0, h - 1);
                sum += kernel[size_t(k + radius)] * plane[size_t(sy) * width + size_t(sx)];
            }
            out[size_t(y) * width + size_t(x)] = sum;
        }
    return out;
}

std::vector<float> blur(const std::vector<float>& plane, uint32_t width, uint32_t height, const std::vector<float>& kernel) {
    return convolve(convolve(plane, width, height, kernel, true), width, height, kernel, false);
}

struct Vec3 {
    float x, y, z;
};

// Linear sRGB primaries and the D65 white (the XYZ of linear RGB 1, 1, 1).
Vec3 rgbToXyz(Vec3 c) {
    return {0.4124564f * c.x + 0.3575761f * c.y + 0.1804375f * c.z, 0.2126729f * c.x + 0.7151522f * c.y + 0.0721750f * c.z,
            0.0193339f * c.x + 0.1191920f * c.y + 0.9503041f * c.z};
}
Vec3 xyzToRgb(Vec3 c) {
    return {3.2404542f * c.x - 1.5371385f * c.y - 0.4985314f * c.z, -0.9692660f * c.x + 1.8760108f * c.y + 0.0415560f * c.z,
            0.0556434f * c.x - 0.2040259f * c.y + 1.0572252f * c.z};
}
constexpr Vec3 kWhite{0.9504700f, 1.0f, 1.0888300f};

// YCxCz: CIELAB without its cube root, the linear opponent space FLIP filters in.
Vec3 xyzToYcxcz(Vec3 c) {
    const float x = c.x / kWhite.x, y = c.y / kWhite.y, z = c.z / kWhite.z;
    return {116.0f * y - 16.0f, 500.0f * (x - y), 200.0f * (y - z)};
}
Vec3 ycxczToXyz(Vec3 c) {
    const float y = (c.x + 16.0f) / 116.0f;
    return {(c.y / 500.0f + y) * kWhite.x, y * kWhite.y, (y - c.z / 200.0f) * kWhite.z};
}

// CIELAB with Hunt's adjustment (chroma scaled by lightness / 100: dark colours differ less).
Vec3 xyzToHuntLab(Vec3 c) {
    const auto f = [](float t) {
        constexpr float delta = 6.0f / 29.0f;
        return t > delta * delta * delta ? std::cbrt(t) : t / (3.0f * delta * delta) + 4.0f / 29.0f;
    };
    const float fx = f(c.x / kWhite.x), fy = f(c.y / kWhite.y), fz = f(c.z / kWhite.z);
    const float lightness = 116.0f * fy - 16.0f;
    return {lightness, 0.01f * lightness * 500.0f * (fx - fy), 0.01f * lightness * 200.0f * (fy - fz)};
}

float hyab(Vec3 p, Vec3 q) { return std::abs(p.x - q.x) + std::hypot(p.y - q.y, p.z - q.z); }

const std::array<float, 256>& srgbToLinear() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) {
            const double c = i / 255.0;
            t[size_t(i)] = static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
        }
        return t;
    }();
    return table;
}

} // namespace

struct PerceptualReference::Planes {
    uint32_t width = 0, height = 0;
    std::vector<Vec3> colour; // filtered, in Hunt-adjusted L*a*b*
    std::vector<float> edges, points;
};

namespace {

PerceptualReference::Planes analyse(const Rgba8Image& image) {
    const uint32_t width = image.width, height = image.height;
    const size_t count = size_t(width) * height;
    if (image.pixels.size() < count * 4) throw std::invalid_argument("perceptual error: an image smaller than its size");
    std::vector<float> opponent[3], luminance(count);
    for (auto& plane : opponent) plane.resize(count);
    const auto& linear = srgbToLinear();
    for (size_t i = 0; i < count; ++i) {
        const uint8_t* p = &image.pixels[i * 4];
        const Vec3 xyz = rgbToXyz({linear[p[0]], linear[p[1]], linear[p[2]]});
        const Vec3 ycxcz = xyzToYcxcz(xyz);
        opponent[0][i] = ycxcz.x;
        opponent[1][i] = ycxcz.y;
        opponent[2][i] = ycxcz.z;
        luminance[i] = xyz.y / kWhite.y;
    }
    static const std::vector<float> filters[3] = {gaussianKernel(sigmaPixels(kSpreadLuminance), 0),
                                                  gaussianKernel(sigmaPixels(kSpreadRedGreen), 0),
                                                  gaussianKernel(sigmaPixels(kSpreadBlueYellow), 0)};
    for (int c = 0; c < 3; ++c) opponent[c] = blur(opponent[c], width, height, filters[c]);

    PerceptualReference::Planes planes;
    planes.width = width;
    planes.height = height;
    planes.colour.resize(count);
    for (size_t i = 0; i < count; ++i) {
        Vec3 rgb = xyzToRgb(ycxczToXyz({opponent[0][i], opponent[1][i], opponent[2][i]}));
        rgb = {std::clamp(rgb.x, 0.0f, 1.0f), std::clamp(rgb.y, 0.0f, 1.0f), std::clamp(rgb.z, 0.0f, 1.0f)};
        planes.colour[i] = xyzToHuntLab(rgbToXyz(rgb));
    }

    const double featureSigma = 0.5 * kFeatureWidthDegrees * kPixelsPerDegree;
    static const std::vector<float> smooth = gaussianKernel(featureSigma, 0), edge = gaussianKernel(featureSigma, 1),
                                    point = gaussianKernel(featureSigma, 2);
    const std::vector<float> smoothX = convolve(luminance, width, height, smooth, true);
    const std::vector<float> edgeX = convolve(convolve(luminance, width, height, edge, true), width, height, smooth, false);
    const std::vector<float> edgeY = convolve(smoothX, width, height, edge, false);
    const std::vector<float> pointX = convolve(convolve(luminance, width, height, point, true), width, height, smooth, false);
    const std::vector<float> pointY = convolve(smoothX, width, height, point, false);
    planes.edges.resize(count);
    planes.points.resize(count);
    for (size_t i = 0; i < count; ++i) {
        planes.edges[i] = std::hypot(edgeX[i], edgeY[i]);
        planes.points[i] = std::hypot(pointX[i], pointY[i]);
    }
    return planes;
}

} // namespace

PerceptualReference::PerceptualReference(const Rgba8Image& reference)
    : reference_(std::make_unique<Planes>(analyse(reference))) {}
PerceptualReference::~PerceptualReference() = default;
PerceptualReference::PerceptualReference(PerceptualReference&&) noexcept = default;
PerceptualReference& PerceptualReference::operator=(PerceptualReference&&) noexcept = default;

PerceptualError PerceptualReference::compare(const Rgba8Image& image) const {
    if (!reference_) throw std::logic_error("perceptual error: a reference that was moved from");
    const Planes& ref = *reference_;
    if (image.width != ref.width || image.height != ref.height)
        throw std::invalid_argument("perceptual error: a " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                                    " image against a " + std::to_string(ref.width) + "x" + std::to_string(ref.height) +
                                    " reference");
    const Planes test = analyse(image);
    static const float largest = std::pow(hyab(xyzToHuntLab(rgbToXyz({0, 1, 0})), xyzToHuntLab(rgbToXyz({0, 0, 1}))),
                                          kColourExponent);
    const float breakPoint = kColourBreak * largest;
    std::vector<float> errors(ref.colour.size());
    double sum = 0.0;
    for (size_t i = 0; i < errors.size(); ++i) {
        const float distance = std::pow(hyab(ref.colour[i], test.colour[i]), kColourExponent);
        const float colour = distance < breakPoint
                                 ? distance * kColourBreakValue / breakPoint
                                 : kColourBreakValue + (distance - breakPoint) / (largest - breakPoint) * (1.0f - kColourBreakValue);
        const float featureDifference = std::max(std::abs(ref.edges[i] - test.edges[i]), std::abs(ref.points[i] - test.points[i]));
        const float feature = std::pow(std::min(featureDifference / std::sqrt(2.0f), 1.0f), kFeatureExponent);
        errors[i] = std::pow(std::min(colour, 1.0f), 1.0f - feature);
        sum += double(errors[i]);
    }
    PerceptualError result;
    if (errors.empty()) return result;
    result.mean = sum / double(errors.size());
    // numpy's percentile: linear between the two ranks around 0.95 (n - 1).
    const double rank = 0.95 * double(errors.size() - 1);
    const size_t below = static_cast<size_t>(rank);
    std::nth_element(errors.begin(), errors.begin() + long(below), errors.end());
    const double low = double(errors[below]);
    const double high = below + 1 < errors.size() ? double(*std::min_element(errors.begin() + long(below) + 1, errors.end())) : low;
    result.p95 = low + (high - low) * (rank - double(below));
    return result;
}

PerceptualError perceptualError(const Rgba8Image& reference, const Rgba8Image& test) {
    return PerceptualReference(reference).compare(test);
}

} // namespace sw::render
