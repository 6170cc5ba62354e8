#include "exercise_scene.h"

namespace fa {

void addExerciseProps(const EmbodimentExercises& e, render::RenderScene& scene, bool promptSphere) {
    const glm::vec3 red(0.80f, 0.06f, 0.05f), blue(0.06f, 0.18f, 0.85f);
    if (promptSphere && e.phase() == ExercisePhase::TouchPrompts && e.posed()) {
        const TouchPrompt& p = e.touches().current();
        const Skeleton& s = e.fitted().skeleton;
        // 5 cm: over the joint's surface (the mesh is about 4 cm deep there), under the 12 cm
        // the touch is counted within.
        if (s.has(p.target))
            scene.spheres.push_back({Vec3(e.joints()[s.bone[index(p.target)]][3]), 0.05,
                                     p.hand == HumanBone::LeftHand ? red : blue});
    }
    if (e.phase() == ExercisePhase::Basketball) {
        const BasketballGame& game = e.game();
        scene.spheres.push_back({game.ball().position, BasketballGame::kBallRadius,
                                 game.ball().colour == BasketballGame::Hand::Left ? red : blue});
        scene.rings.push_back({game.basket(), BasketballGame::kBasketRadius, 0.012, glm::vec3(0.95f, 0.35f, 0.05f)});
    }
}

}  // namespace fa
