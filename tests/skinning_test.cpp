// SkinningPalette, the per-frame float palette, against skinningPalette() in double, on a fitted
// 67-joint preset posed by the solver over an exercise: the same matrices to float rounding.
#include "skinning.h"

#include <gtest/gtest.h>

#include <span>
#include <vector>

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

TEST(SkinningPalette, RefusesSpansOfTheWrongLength) {
    const SolverFixture f = makeSolverFixture(SimScript::Arms, 3, "SA_male");
    const SkinningPalette palette(f.fitted, f.inverseBind);
    std::vector<glm::mat4> model(palette.jointCount()), out(palette.jointCount() - 1);
    EXPECT_THROW(palette.run(model, out), std::logic_error);
}

}  // namespace
}  // namespace fa
