// What the renderer's test files share (render_test, render_capture_test, render_props_test,
// render_texture_test, render_bad_input_test): one Vulkan context with the validation layer on
// and one renderer per suite, every test failing on any warning or error the layer reports, a
// front view with its pixels' rays, and comparisons of two pictures pixel by pixel.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "renderer.h"

namespace fa::render::gpu_test {

constexpr uint32_t kW = 400, kH = 300;

// Sum over R, G and B of the absolute difference, 0 to 765.
inline int difference(const RgbaImage& a, const RgbaImage& b, int x, int y) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d += std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c]));
    return d;
}

inline bool onPicture(const glm::dvec3& px) {
    return px.z >= 0 && px.z <= 1 && px.x >= 0 && px.y >= 0 && px.x < kW && px.y < kH;
}

// The ray through the middle of pixel (x, y) of the suite's picture drawn from `camera`: from
// the near plane, a unit direction. What a test compares a pixel with its geometry along.
inline void pixelRay(const Camera& camera, int x, int y, Vec3& out_from, Vec3& out_direction) {
    const glm::dmat4 inverse = glm::inverse(camera.viewProjection());
    const glm::dvec2 ndc(2.0 * (x + 0.5) / kW - 1.0, 2.0 * (y + 0.5) / kH - 1.0);
    const glm::dvec4 n = inverse * glm::dvec4(ndc, 0.0, 1.0), f = inverse * glm::dvec4(ndc, 1.0, 1.0);
    out_from = Vec3(n) / n.w;
    out_direction = glm::normalize(Vec3(f) / f.w - out_from);
}

// A test file's view of its scene: from `eye` towards `target`, `fov` radians vertically, over
// the suite's picture.
struct FrontView {
    Vec3 eye, target;
    double fov = 0;
    Camera camera() const { return lookAtCamera(eye, target, fov, double(kW) / kH); }
    // Metres one pixel spans at `distance` from the eye.
    double pixelAt(double distance) const { return 2.0 * distance * std::tan(fov / 2) / kH; }
};

// Equal scenes give equal pixels (lighting and rasterisation are deterministic); over this,
// two pictures differ at a pixel.
constexpr int kDiffers = 6;

class GpuSuite : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        auto c = GpuContextBuilder().requestValidation(true).build();
        ASSERT_TRUE(c) << c.error();
        context_ = std::move(c.value()).release();
        auto r = Renderer::build(*context_, kW, kH);
        ASSERT_TRUE(r) << r.error();
        renderer_ = std::move(r.value()).release();
    }
    static void TearDownTestSuite() {
        delete renderer_;
        renderer_ = nullptr;
        if (context_) {
            // Whatever the renderer forgot to destroy is reported here, at its destruction.
            EXPECT_EQ(context_->validation().warningsAndErrors(), 0);
            for (const std::string& m : context_->validation().messages()) ADD_FAILURE() << m;
        }
        delete context_;
        context_ = nullptr;
    }
    void TearDown() override {
        ASSERT_NE(context_, nullptr);
        EXPECT_EQ(context_->validation().warningsAndErrors(), 0);
        for (const std::string& m : context_->validation().messages()) ADD_FAILURE() << m;
    }

    static GpuContext* context_;
    static Renderer* renderer_;
};
inline GpuContext* GpuSuite::context_ = nullptr;
inline Renderer* GpuSuite::renderer_ = nullptr;

}  // namespace fa::render::gpu_test
