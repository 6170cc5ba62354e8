// `fitted-avatars make-avatar (--preset NAME | --proportions FILE.json) --out AVATAR.glb`
#include <cstdio>
#include <filesystem>
#include <string>

#include "arguments.h"
#include "atomic_file.h"
#include "glb_writer.h"
#include "procedural_avatar.h"
#include "usage_error.h"
#include "verbs.h"

namespace fa {

static constexpr const char* kMakeAvatarHelp = R"(usage: fitted-avatars make-avatar (--preset NAME | --proportions FILE.json) --out AVATAR.glb

A humanoid avatar as a skinned glTF 2.0 binary: 67 joints named as Mixamo names them (Hips,
Spine, Spine1, Spine2, Neck, Head, HeadTop_End, LeftEye, LeftShoulder, LeftArm, LeftForeArm,
LeftHand and its fingers LeftHandThumb1..4 to LeftHandPinky1..4, LeftUpLeg, LeftLeg, LeftFoot,
LeftToeBase, LeftToe_End and the Right twins) in a T-pose, and a body of about 25 000
triangles in skin, shirt, trousers and a dark material for hair, eyes and shoes. Metres, +Y
up, the floor at y = 0, the avatar FACING -Z with its right hand toward +X (as VRM 0.x).

--preset NAME        one of the seed paper's ten avatars (section 4.1):
    SA_male, SA_female      the Standard Avatar, after the Vitruvian Man: the shoulders a
                            quarter of the stature across (their joints a fifth of it
                            apart), the navel at 0.618 of the stature (the golden ratio)
    N_SA_male, N_SA_female  SA with the shoulder joints 15% closer together
    W_SA_male, W_SA_female  SA with the shoulder joints 15% further apart
    L_LA_male, L_LA_female  SA with 8% longer legs at the same stature and eye height
    S_LA_male, S_LA_female  SA with 8% shorter legs at the same stature and eye height
                            (males 1.75 m tall, females 1.63 m)
--proportions FILE   a JSON object of any of the fields below (metres unless said); the
                     rest are SA_male's, or SA_female's when "gender" is "female", scaled to
                     "stature" when it is given. Unknown fields are refused.
--out FILE           the .glb to write

Proportions fields (SA_male / SA_female):
)";

namespace {

std::string fieldTable() {
    const AvatarProportions male = *presetProportions("SA_male"), female = *presetProportions("SA_female");
    std::string out = "  gender             \"male\" or \"female\": shape details (chest, hips, hair)\n";
    for (const ProportionField& f : proportionFields()) {
        char line[200];
        std::snprintf(line, sizeof line, "  %-18s %-48s %.3f / %.3f\n", f.key, f.meaning, male.*f.member,
                      female.*f.member);
        out += line;
    }
    return out;
}

}  // namespace

int runMakeAvatar(const VerbArgs& argv) {
    const Arguments args(argv, {"--preset", "--proportions", "--out"});
    if (args.help()) {
        std::fputs(kMakeAvatarHelp, stdout);
        std::fputs(fieldTable().c_str(), stdout);
        return 0;
    }
    if (!args.positionals().empty()) throw UsageError("unexpected argument '" + args.positionals()[0] + "'");
    if (args.has("--preset") == args.has("--proportions"))
        throw UsageError("needs exactly one of --preset NAME and --proportions FILE.json");
    const std::string out = args.required("--out");
    checkWritableFolder(out);  // before the mesh, which takes a second or more

    AvatarProportions proportions;
    std::string name;
    if (auto preset = args.value("--preset")) {
        auto p = presetProportions(*preset);
        if (!p) {
            std::string names;
            for (const std::string& n : presetNames()) names += (names.empty() ? "" : ", ") + n;
            throw UsageError("--preset '" + *preset + "' is not one of " + names);
        }
        proportions = *p;
        name = *preset;
    } else {
        const std::string file = *args.value("--proportions");
        proportions = readProportions(file);
        name = std::filesystem::path(file).stem().string();
    }

    const Avatar avatar = makeProceduralAvatar(proportions, name);
    writeFileAtomically(out, formatGlb(avatar));
    size_t triangles = 0;
    for (const AvatarPrimitive& p : avatar.primitives) triangles += p.indices.size() / 3;
    std::printf("make-avatar %s: %zu joints, %zu triangles, eye height %.3f m, written to %s\n", name.c_str(),
                avatar.skeleton.joints.size(), triangles, avatar.skeleton.eyeHeight, out.c_str());
    return 0;
}

}  // namespace fa
