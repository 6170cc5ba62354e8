// What one avatar costs per frame (README, "Performance"): one two-bone IK, the full-body
// solve, the skinning palette, and solve + palette, for the 67-joint SA_male preset fitted to
// a simulated user and driven by the arms exercise's device poses. The frames are cycled so
// that no two consecutive iterations see the same pose (the branch predictor and the caches
// must not learn one frame). A command, not a timed test: nothing here asserts on time.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <benchmark/benchmark.h>

#include <span>
#include <vector>

#include "reference_pose_solver.h"
#include "skinning.h"
#include "solver_fixture.h"
#include "spring_avatar.h"
#include "spring_bone_job.h"
#include "two_bone_ik.h"
#include "vmc_sender.h"

namespace fa {
namespace {

using testing_support::SolverFixture;

const SolverFixture& fixture() {
    static const SolverFixture f = testing_support::makeSolverFixture(SimScript::Arms, 3, "SA_male");
    return f;
}

// Left arms as the solver meets them: shoulder, elbow and wrist where a frame's solve left
// them, reaching for the wrist point of the controller 11 frames later, so every job bends.
std::vector<TwoBoneIkJob> armJobs() {
    const SolverFixture& f = fixture();
    const Skeleton& s = f.solver->skeleton();
    std::vector<TwoBoneIkJob> jobs;
    std::vector<glm::dmat4> world;
    auto at = [&](HumanBone b) { return Vec3(world[s.bone[index(b)]][3]); };
    for (size_t k = 0; k + 11 < f.frames.size(); ++k) {
        f.solver->solve(f.frames[k], world);
        TwoBoneIkJob job;
        job.root = at(HumanBone::LeftUpperArm);
        job.middle = at(HumanBone::LeftLowerArm);
        job.end = at(HumanBone::LeftHand);
        job.target = transformPoint(f.frames[k + 11][index(BodyPart::LeftHand)], f.wristOffset);
        job.pole = Vec3(-0.3, -0.6, 0.6);
        jobs.push_back(job);
    }
    return jobs;
}

void BM_TwoBoneIkJob(benchmark::State& state) {
    std::vector<TwoBoneIkJob> jobs = armJobs();
    size_t k = 0;
    for (auto _ : state) {
        TwoBoneIkJob& job = jobs[k];
        benchmark::DoNotOptimize(job.Run());
        benchmark::DoNotOptimize(job.rootRotation);
        if (++k == jobs.size()) k = 0;
    }
}
BENCHMARK(BM_TwoBoneIkJob);

void BM_FullBodySolve(benchmark::State& state) {
    const SolverFixture& f = fixture();
    std::vector<glm::mat4> model(f.solver->jointCount());
    size_t k = 0;
    for (auto _ : state) {
        f.solver->solve(f.frames[k], std::span<glm::mat4>(model));
        benchmark::DoNotOptimize(model.data());
        benchmark::ClobberMemory();
        if (++k == f.frames.size()) k = 0;
    }
    state.counters["joints"] = double(model.size());
}
BENCHMARK(BM_FullBodySolve);

void BM_SkinningPalette(benchmark::State& state) {
    const SolverFixture& f = fixture();
    const SkinningPalette palette(f.fitted, f.inverseBind);
    // A few dozen solved poses to cycle through (the palette's cost does not depend on the pose,
    // but its inputs should not sit in one cache line set).
    std::vector<std::vector<glm::mat4>> models;
    for (size_t k = 0; k < f.frames.size(); k += f.frames.size() / 32 + 1) {
        models.emplace_back(f.solver->jointCount());
        f.solver->solve(f.frames[k], std::span<glm::mat4>(models.back()));
    }
    std::vector<glm::mat4> out(palette.jointCount());
    size_t k = 0;
    for (auto _ : state) {
        palette.run(models[k], out);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
        if (++k == models.size()) k = 0;
    }
}
BENCHMARK(BM_SkinningPalette);

// The figure the goal is stated in: one avatar, one frame, everything the renderer needs.
void BM_SolveAndPalette(benchmark::State& state) {
    const SolverFixture& f = fixture();
    const SkinningPalette palette(f.fitted, f.inverseBind);
    std::vector<glm::mat4> model(f.solver->jointCount()), out(palette.jointCount());
    size_t k = 0;
    for (auto _ : state) {
        f.solver->solve(f.frames[k], std::span<glm::mat4>(model));
        palette.run(model, out);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
        if (++k == f.frames.size()) k = 0;
    }
}
BENCHMARK(BM_SolveAndPalette);

// For comparison: the double-precision convenience call, and the solver as it was before the
// rewrite (tests/reference_pose_solver.h) with the palette as skinningPalette() computes it.
void BM_SolveDoubleVector(benchmark::State& state) {
    const SolverFixture& f = fixture();
    std::vector<glm::dmat4> world;
    size_t k = 0;
    for (auto _ : state) {
        f.solver->solve(f.frames[k], world);
        benchmark::DoNotOptimize(world.data());
        benchmark::ClobberMemory();
        if (++k == f.frames.size()) k = 0;
    }
}
BENCHMARK(BM_SolveDoubleVector);

void BM_ReferenceSolveAndPalette(benchmark::State& state) {
    const SolverFixture& f = fixture();
    const reference::ReferencePoseSolver solver(f.fitted, *f.profile.offsets, f.profile, f.wristOffset);
    std::vector<glm::dmat4> world;
    size_t k = 0;
    for (auto _ : state) {
        solver.solve(f.frames[k], world);
        benchmark::DoNotOptimize(skinningPalette(world, f.fitted, f.inverseBind).data());
        benchmark::ClobberMemory();
        if (++k == f.frames.size()) k = 0;
    }
}
BENCHMARK(BM_ReferenceSolveAndPalette);

// Spring bones (engine/anim/spring_bone_job.h): one 90 Hz step of 100 spring joints (ten strands of
// ten) with 10 sphere colliders, on the fixture's preset with hair added, each pose solved
// beforehand so that only the step is timed.
void BM_SpringBoneStep(benchmark::State& state) {
    const SolverFixture& f = fixture();
    Avatar avatar;
    avatar.skeleton = f.fitted.skeleton;  // the hair is hung on the fitted skeleton's head
    avatar.inverseBind = f.inverseBind;
    testing_support::addHair(avatar, {.strands = 10, .jointsPerStrand = 10, .colliders = 10});
    FittedSkeleton fitted = f.fitted;
    fitted.skeleton = avatar.skeleton;
    const PoseSolver solver(fitted, *f.profile.offsets, f.profile, f.wristOffset);
    const SpringBoneRig rig(avatar.springBones, fitted);
    std::vector<std::vector<glm::mat4>> models;
    for (size_t k = 0; k < f.frames.size(); k += f.frames.size() / 32 + 1) {
        models.emplace_back(solver.jointCount());
        solver.solve(f.frames[k], std::span<glm::mat4>(models.back()));
    }
    SpringBoneState springs;
    springs.reset(rig);
    SpringBoneJob job;
    job.rig = &rig;
    job.state = &springs;
    job.model = models[0];
    job.Run();  // the tails at rest
    job.deltaTime = 1.0f / 90.0f;
    size_t k = 0;
    for (auto _ : state) {
        job.model = models[k];
        job.Run();
        benchmark::DoNotOptimize(springs.currentTail.data());
        benchmark::ClobberMemory();
        if (++k == models.size()) k = 0;
    }
    state.counters["spring_joints"] = double(rig.boneCount());
    state.counters["colliders"] = double(rig.colliderCount());
}
BENCHMARK(BM_SpringBoneStep);

// Issue 19's VMC figure: one frame from the solved pose to its datagrams on the wire, bundled
// (the bones' rotations relative to the rest pose, Unity's frame, OSC packing, sendto), to a
// UDP socket of this process on loopback that is never read: the kernel drops what does not
// fit, as a receiver that falls behind would, and the send costs the same.
void BM_VmcFrame(benchmark::State& state) {
    const SolverFixture& f = fixture();
    const int receiver = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof address;
    if (receiver < 0 || bind(receiver, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 ||
        getsockname(receiver, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
        state.SkipWithError("no loopback UDP socket");
        return;
    }
    // No rate cap: every iteration is a frame sent.
    VmcSender sender({"127.0.0.1", ntohs(address.sin_port)}, f.fitted.skeleton, {.bundled = true, .maxRate = 1e9},
                     [](const std::string&) {});
    std::vector<std::vector<glm::dmat4>> worlds;
    for (size_t k = 0; k < f.frames.size(); k += f.frames.size() / 32 + 1) {
        worlds.emplace_back();
        f.solver->solve(f.frames[k], worlds.back());
    }
    size_t k = 0;
    double time = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(sender.send(worlds[k], time, VmcCalibrationState::Calibrated));
        time += 1.0 / 90.0;
        if (++k == worlds.size()) k = 0;
    }
    state.counters["failed_sends"] = double(sender.failedSends());
    close(receiver);
}
BENCHMARK(BM_VmcFrame);

}  // namespace
}  // namespace fa

BENCHMARK_MAIN();
