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

// Issue 19's goal: step 3 run on the exported avatar with the same profile changes no chain by
// more than 0.1 mm. Step 3's result satisfies step 3 (calibration/skeleton_fit.h), so fitting
// its own result again in memory changes nothing, and the exported file, loaded as any avatar
// (the loader stands it on its lowest vertex, which the fit leaves on the floor), must fit as
// that does, for the presets, cryptovoxels (whose head is large for its neck) and VRM 1.0 alike.
TEST(ExportCli, StepThreeOnTheExportedAvatarChangesNoChainByMoreThanATenthOfAMillimetre) {
    const Profile profile = readProfile(kDir / "profile.json");
    for (const Case& c : cases()) {
        const AvatarSourceBytes source = resolveAvatarSource(c.source);
        const FittedSkeleton first =
            fitSkeleton(parseAvatar(source.bytes, source.name, source.baseDir, source.binary).skeleton, profile, ScalingMethod::Fitted);
        const FittedSkeleton twice = fitSkeleton(first.skeleton, profile, ScalingMethod::Fitted);
        const FittedSkeleton again = fitSkeleton(loadAvatar(kDir / c.exported).skeleton, profile, ScalingMethod::Fitted);
        ASSERT_EQ(first.chains.size(), again.chains.size()) << c.exported;
        double change = 0, ownFit = 0;
        for (size_t k = 0; k < first.chains.size(); ++k) {
            EXPECT_EQ(first.chains[k].chain, again.chains[k].chain);
            change = std::max(change, std::abs(again.chains[k].fitted - first.chains[k].fitted));
            ownFit = std::max(ownFit, std::abs(twice.chains[k].fitted - first.chains[k].fitted));
        }
        EXPECT_LE(change, 1e-4) << c.exported;
        EXPECT_LE(ownFit, 1e-9) << c.exported;
        EXPECT_NEAR(again.uniformScale, 1.0, 1e-6) << c.exported;
        std::printf("export_cli_test: %s: largest chain change %.5f mm (step 3 on its own fit in memory %.7f mm); uniform "
                    "scale %.3f, again %.7f\n",
                    c.exported.c_str(), change * 1000, ownFit * 1000, first.uniformScale, again.uniformScale);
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
