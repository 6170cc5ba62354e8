// SkinningPalette, the per-frame float palette, against skinningPalette() in double, on a fitted
// 67-joint preset posed by the solver over an exercise: the same matrices to float rounding.
#include "skinning.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "affine_products.h"
#include "cpu_dispatch.h"
#include "solver_fixture.h"

namespace fa {
namespace {

using namespace testing_support;

TEST(SkinningPalette, MatchesSkinningPaletteOverAnExercise) {
    const SolverFixture f = makeSolverFixture(SimScript::Arms, 3, "SA_male");
    const SkinningPalette palette(f.fitted, f.inverseBind);
    ASSERT_EQ(palette.jointCount(), f.solver->jointCount());
    std::vector<glm::dmat4> world;
    std::vector<glm::mat4> model(f.solver->jointCount()), fast(palette.jointCount());
    double worstTranslation = 0, worstLinear = 0;
    for (size_t k = 0; k < f.frames.size(); k += 7) {
        f.solver->solve(f.frames[k], world);
        f.solver->solve(f.frames[k], std::span<glm::mat4>(model));
        const std::vector<glm::dmat4> expected = skinningPalette(world, f.fitted, f.inverseBind);
        palette.run(model, fast);
        for (size_t j = 0; j < expected.size(); ++j) {
            for (int c = 0; c < 3; ++c)
                for (int r = 0; r < 4; ++r)
                    worstLinear = std::max(worstLinear, std::abs(double(fast[j][c][r]) - expected[j][c][r]));
            worstTranslation = std::max(worstTranslation, glm::distance(Vec3(glm::dvec4(fast[j][3])), Vec3(expected[j][3])));
        }
    }
    // Float keeps about seven digits: a micrometre in the stage's few metres, 1e-6 in the
    // (unit-sized) linear part.
    EXPECT_LT(worstTranslation, 1e-5) << "metres";
    EXPECT_LT(worstLinear, 1e-5);
}

// The affine products under every instruction set the processor has (the portable loop, AVX2 +
// FMA, AVX-512) against a plain double product, gathered and scattered through index arrays.
TEST(SkinningPalette, EveryInstructionSetMakesTheSameAffineProducts) {
    std::vector<glm::mat4> a, b;
    for (int k = 0; k < 40; ++k) {
        const double t = 0.37 * k;
        const Quat q = glm::normalize(Quat(std::cos(t), 0.3 * std::sin(t), -0.2, 0.5 * std::sin(2 * t)));
        glm::dmat4 m(glm::mat3_cast(q));
        m[3] = glm::dvec4(0.1 * k, -0.5 + 0.02 * k, std::sin(t), 1.0);
        (k % 2 ? a : b).push_back(glm::mat4(m));
        if (k % 2 == 0) b.back()[1] *= 1.5f;  // stretched, as the palette's bind side may be
    }
    const std::vector<std::uint16_t> aIndex = {3, 0, 19, 7, 7, 12, 1, 18, 2, 5, 9, 11, 4, 6, 8, 10, 13, 14, 15, 16};
    const std::vector<std::uint16_t> outIndex = {19, 18, 17, 16, 15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0};
    for (cpu::Path path : {cpu::Path::Portable, cpu::Path::Avx2, cpu::Path::Avx512}) {
        const cpu::Path taken = cpu::use(path);
        SCOPED_TRACE(cpu::name(taken));
        std::vector<glm::mat4> out(20, glm::mat4(0.0f)), direct(20);
        multiplyAffine(a.data(), aIndex.data(), b.data(), out.data(), outIndex.data(), 20);
        multiplyAffine(a.data(), nullptr, b.data(), direct.data(), nullptr, 20);
        double worst = 0;
        for (size_t i = 0; i < 20; ++i) {
            const glm::dmat4 expected = glm::dmat4(a[aIndex[i]]) * glm::dmat4(b[i]);
            const glm::dmat4 expectedDirect = glm::dmat4(a[i]) * glm::dmat4(b[i]);
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r) {
                    worst = std::max(worst, std::abs(double(out[outIndex[i]][c][r]) - expected[c][r]));
                    worst = std::max(worst, std::abs(double(direct[i][c][r]) - expectedDirect[c][r]));
                }
        }
        EXPECT_LT(worst, 1e-5);  // float rounding of entries up to a few units
    }
    cpu::use(cpu::best());
}

TEST(SkinningPalette, RefusesSpansOfTheWrongLength) {
    const SolverFixture f = makeSolverFixture(SimScript::Arms, 3, "SA_male");
    const SkinningPalette palette(f.fitted, f.inverseBind);
    std::vector<glm::mat4> model(palette.jointCount()), out(palette.jointCount() - 1);
    EXPECT_THROW(palette.run(model, out), std::logic_error);
}

}  // namespace
}  // namespace fa
