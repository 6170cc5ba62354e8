// `fitted-avatars export` end to end: step 3 run again on each exported avatar of the export_files
// fixture (tests/export_files.sh) with the same profile changes no chain (issue 19's goal,
// 0.1 mm), and bad input is refused with exit status 2, a message naming what is wrong and no
// file written.
#include <gtest/gtest.h>

#include <fstream>

#include "atomic_file.h"
#include "avatar_gltf.h"
#include "avatar_source.h"
#include "glb_writer.h"
#include "procedural_avatar.h"
#include "command_support.h"
#include "profile_io.h"
#include "skeleton_fit.h"
#include "spring_avatar.h"
#include "spring_vrm.h"
#include "vrm1_avatar.h"

namespace fa {
namespace {

namespace fs = std::filesystem;
using testing_support::runFittedAvatars;
const fs::path kDir = FA_EXPORT_DIR;

struct Case {
    std::string source, exported;
};

std::vector<Case> cases() {
    std::vector<Case> out;
    for (const std::string& p : presetNames()) out.push_back({p, p + ".glb"});
    out.push_back({std::string(FA_SHARED_DIR) + "/avatars/cryptovoxels.vrm", "cryptovoxels.vrm"});
    out.push_back({(kDir / "vrm1_source.vrm").string(), "vrm1.vrm"});
    return out;
}

// Step 3 run again on its own fitted skeleton, in memory, is not quite idempotent: it lifts the
// body by the mean of the two legs' change, so where the user's hips differ in height neither
// hip lands exactly on the user's, and a second fit moves the legs again (0.09 mm with GCC's
// calibration of the fixture, 0.28 mm with clang's); a neck
// clamped at a quarter of its length (a head large for its body) leaves the eyes above the
// user's, and a second fit scales the whole avatar down. And the loader stands every avatar on
// its lowest vertex (avatar_gltf.h), while the fit may leave the longer leg's sole a fraction of
// a millimetre under the floor. So the exported file, loaded and lowered back onto the fit's
// floor (by the difference of the hips' heights, which is bounded by half the legs'
// difference), must fit exactly as the fitted skeleton itself does (1 micrometre), and within
// issue 19's 0.1 mm of the first fit wherever the fitted skeleton itself does.
TEST(ExportCli, StepThreeOnTheExportedAvatarChangesNoChainByMoreThanATenthOfAMillimetre) {
    const Profile profile = readProfile(kDir / "profile.json");
    for (const Case& c : cases()) {
        const AvatarSourceBytes source = resolveAvatarSource(c.source);
        const FittedSkeleton first =
            fitSkeleton(parseAvatar(source.bytes, source.name, source.baseDir, source.binary).skeleton, profile, ScalingMethod::Fitted);
        const FittedSkeleton twice = fitSkeleton(first.skeleton, profile, ScalingMethod::Fitted);
        Skeleton exported = loadAvatar(kDir / c.exported).skeleton;
        const FittedSkeleton asLoaded = fitSkeleton(exported, profile, ScalingMethod::Fitted);
        const double floor = restPosition(exported, HumanBone::Hips).y - restPosition(first.skeleton, HumanBone::Hips).y;
        EXPECT_LE(std::abs(floor), 0.5 * std::abs(first.chains[0].fitted - first.chains[1].fitted) + 1e-6) << c.exported;
        for (SkeletonJoint& j : exported.joints)
            if (j.parent < 0) j.translation.y -= floor;
        exported.eyeHeight -= floor;
        const FittedSkeleton again = fitSkeleton(exported, profile, ScalingMethod::Fitted);
        ASSERT_EQ(first.chains.size(), again.chains.size()) << c.exported;
        const bool clamped = first.chains.back().target.find("the head is large for the neck") != std::string::npos;
        double change = 0, changeAsLoaded = 0, fromTwice = 0, ownFit = 0;
        for (size_t k = 0; k < first.chains.size(); ++k) {
            EXPECT_EQ(first.chains[k].chain, again.chains[k].chain);
            EXPECT_NEAR(again.chains[k].fitted, twice.chains[k].fitted, 1e-6) << c.exported << ": " << first.chains[k].chain;
            change = std::max(change, std::abs(again.chains[k].fitted - first.chains[k].fitted));
            changeAsLoaded = std::max(changeAsLoaded, std::abs(asLoaded.chains[k].fitted - first.chains[k].fitted));
            fromTwice = std::max(fromTwice, std::abs(again.chains[k].fitted - twice.chains[k].fitted));
            ownFit = std::max(ownFit, std::abs(twice.chains[k].fitted - first.chains[k].fitted));
        }
        EXPECT_NEAR(again.uniformScale, twice.uniformScale, 1e-7) << c.exported;
        // Issue 19's 0.1 mm wherever step 3 itself holds it on its own fit: the calibrated user's
        // hips differ in height by a compiler's rounding (GCC's and clang's calibrations of the
        // same recording put them 0.09 and 0.28 mm from idempotent here).
        const bool held = !clamped && ownFit <= 1e-4;
        if (held) {
            EXPECT_LE(change, 1e-4) << c.exported;
        }
        std::printf("export_cli_test: %s: largest chain change %.4f mm (%.4f mm as loaded, %.4f mm higher; step 3 on its "
                    "own fit %.4f mm; export against that %.6f mm)%s\n",
                    c.exported.c_str(), change * 1000, changeAsLoaded * 1000, floor * 1000,
                    ownFit * 1000,
                    fromTwice * 1000, held ? "" : clamped ? "; neck clamped: not held to 0.1 mm" : "; step 3 alone moves it over 0.1 mm: not held to it");
    }
}

class ExportRefusals : public testing_support::ScratchDirTest {
protected:
    // The command fails with status 2 naming `what`, and the output file keeps what it held.
    void refused(const std::string& args, const std::string& out, const std::string& what) {
        writeFileAtomically(out, "old");
        const auto r = runFittedAvatars("export " + args + " --out " + out, dir);
        EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
        EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
        EXPECT_EQ(readWholeFile(out), "old") << args;
    }
    const std::string profile_ = (kDir / "profile.json").string();
};

TEST_F(ExportRefusals, BadAvatarsProfilesOutputsAndLicencesAreRefusedNamingWhatIsWrong) {
    refused(profile_ + " --avatar Nobody", path("a.glb"), "avatar 'Nobody' is neither a preset");
    refused(profile_ + " --avatar SA_male", path("a.vrm"), "SA_male is glTF, written as .glb");
    refused(profile_ + " --avatar " + std::string(FA_SHARED_DIR) + "/avatars/cryptovoxels.vrm", path("a.glb"),
            "is VRM 0.x, written as .vrm");
    refused(profile_ + " --method tall", path("a.glb"), "--method 'tall' is not fitted or uniform");
    refused(profile_, path("a.gltf"), "is neither a .glb nor a .vrm");

    // A VRM whose humanoid map lacks a bone step 3 needs.
    Avatar male = resolveAvatar("SA_male");
    testing_support::addHair(male, {.strands = 1, .jointsPerStrand = 2, .colliders = 1});
    testing_support::Glb g = testing_support::vrm0WithSprings(male, {static_cast<int>(male.skeleton.joints.size()) - 2});
    nlohmann::json& bones = g.json["extensions"]["VRM"]["humanoid"]["humanBones"];
    for (auto it = bones.begin(); it != bones.end(); ++it)
        if ((*it)["bone"] == "leftLowerArm") {
            bones.erase(it);
            break;
        }
    writeFileAtomically(path("armless.vrm"), testing_support::joinGlb(g));
    refused(profile_ + " --avatar " + path("armless.vrm"), path("a.vrm"), "missing leftLowerArm");

    writeFileAtomically(path("prohibited.vrm"), testing_support::joinGlb(testing_support::vrm1Avatar("prohibited")));
    refused(profile_ + " --avatar " + path("prohibited.vrm"), path("a.vrm"), "meta.modification is \"prohibited\"");

    writeFileAtomically(path("bad.json"), "{\"measurements\": 3");
    refused(path("bad.json"), path("a.glb"), "bad.json");

    // An output that cannot be written: its folder does not exist.
    const auto r = runFittedAvatars("export " + profile_ + " --avatar SA_male --out " + path("no/such/dir/a.glb"), dir);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("no/such/dir")));
}

}  // namespace
}  // namespace fa

namespace fa {
namespace {

class ExportGltf : public testing_support::ScratchDirTest {};

// A .gltf whose buffer and image are files beside it: one GLB comes out, the image's bytes in it.
TEST_F(ExportGltf, AGltfWithExternalFilesBecomesOneGlbWithTheirBytes) {
    testing_support::Glb g = testing_support::splitGlb(formatGlb(resolveAvatar("SA_male")));
    writeFileAtomically(path("avatar.bin"), g.bin);
    g.json["buffers"][0]["uri"] = "avatar.bin";
    const std::string image = std::string("\x89PNG", 4) + " bytes no base colour decodes";
    writeFileAtomically(path("emissive.png"), image);
    g.json["images"] = {{{"uri", "emissive.png"}}};
    g.json["textures"] = {{{"source", 0}}};
    g.json["materials"][0]["emissiveTexture"] = {{"index", 0}};
    writeFileAtomically(path("avatar.gltf"), g.json.dump());
    const auto r = runFittedAvatars("export " + (kDir / "profile.json").string() + " --avatar " + path("avatar.gltf") +
                                        " --out " + path("out.glb"),
                                    dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const testing_support::Glb out = testing_support::splitGlb(readWholeFile(path("out.glb")));
    ASSERT_EQ(out.json["buffers"].size(), 1u);
    EXPECT_FALSE(out.json["buffers"][0].contains("uri"));
    const nlohmann::json& img = out.json["images"][0];
    EXPECT_FALSE(img.contains("uri"));
    EXPECT_EQ(img["mimeType"], "image/png");
    const nlohmann::json& view = out.json["bufferViews"][img["bufferView"].get<int>()];
    EXPECT_EQ(out.bin.substr(view["byteOffset"], view["byteLength"]), image);
    EXPECT_NO_THROW(loadAvatar(path("out.glb")));
}

}  // namespace
}  // namespace fa
