// `fitted-avatars adjust PROFILE.json [--arm-length-left D] ... [--reset] [--out OUT.json]`: the
// fine adjustment after calibration (profile_adjustment.h). Not in cli.md; the project adds it
// as it adds `study`.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>

#include "arguments.h"
#include "avatar_source.h"
#include "plausibility.h"
#include "profile_adjustment.h"
#include "profile_io.h"
#include "text.h"
#include "usage_error.h"
#include "verbs.h"

namespace fa {

static constexpr const char* kAdjustHelp = R"(usage: fitted-avatars adjust PROFILE.json [--arm-length-left D] [--arm-length-right D]
                              [--leg-length D] [--torso-length D] [--shoulder-width D]
                              [--head-center DX,DY,DZ] [--reset | --adjustments-of OTHER.json]
                              [--out OUT.json]

Fine adjustment after calibration: small signed changes, in metres, to the lengths step 3 fits
the avatar to. Each change counts from what calibration measured (kept in the profile's
"adjustments"), so giving the same flag twice does not add up; a flag not given keeps the
profile's change. The walk-in offsets are taken again with the adjusted body, as animate takes
them. Prints the measurements before and after and the plausibility warnings.
--arm-length-left, --arm-length-right  L_arm, shoulder joint to wrist
--leg-length      L_leg, and the hip joints' height where leg swings measured them
--torso-length    the shoulder joints' height (the neck bone takes up the difference)
--shoulder-width  d, the shoulder joints apart (half each side)
                  each within the smaller of 10 cm and 20 % of the measured length
--head-center     C_head moved in the HMD's frame (+X right, +Y up, +Z back), within 5 cm an axis
--reset           every change back to zero: the profile as calibration measured it, byte for byte
                  (the flags given with it are made from there)
--adjustments-of  the changes of OTHER.json (an adjusted profile) made to this one, measured anew
--out             where to write (default: PROFILE.json rewritten, atomically)
Without a change, --reset or --adjustments-of it prints the profile's adjustment and writes nothing.
)";

namespace {

std::string flagOf(const std::string& key) {
    std::string flag = "--" + key;
    for (char& c : flag)
        if (c == '_') c = '-';
    return flag;
}

// A signed number of metres, all of the text; "+0.01" as well as "0.01".
double metresFrom(const std::string& flag, std::string text) {
    const std::string given = text;
    if (!text.empty() && text[0] == '+') text.erase(0, 1);
    double v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
        throw UsageError(flag + " '" + given + "' is not a number of metres (+0.01 is a centimetre more)");
    return v;
}

Vec3 vectorFrom(const std::string& flag, const std::string& text) {
    Vec3 v(0.0);
    size_t start = 0;
    for (int axis = 0; axis < 3; ++axis) {
        const size_t comma = text.find(',', start);
        if ((axis < 2) == (comma == std::string::npos))
            throw UsageError(flag + " '" + text + "' is not DX,DY,DZ in metres");
        v[axis] = metresFrom(flag, text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        start = comma + 1;
    }
    return v;
}

std::string signedCm(double metres) { return formatText("%+.1f cm", metres * 100.0); }

void printComparison(const Profile& before, const Profile& after) {
    const MeasuredBody measured = measuredBody(after);
    const AdjustmentChange none{};
    const AdjustmentChange& was = before.adjustments ? before.adjustments->change : none;
    const AdjustmentChange& now = after.adjustments ? after.adjustments->change : none;
    std::printf("  %-17s %9s  %9s -> %9s  %s\n", "", "measured", "change", "change", "fitted to");
    for (int k = 0; k < kAdjustedLengthCount; ++k) {
        const auto length = static_cast<AdjustedLength>(k);
        std::printf("  %-17s %7.3f m  %9s -> %9s  %.3f m\n", adjustedLengthKey(length),
                    measuredLength(measured.measurements, length), signedCm(lengthChange(was, length)).c_str(),
                    signedCm(lengthChange(now, length)).c_str(), measuredLength(after.measurements, length));
    }
    std::printf("  %-17s %7.3f m  %9s    %9s  %.3f m  (what the torso leaves below the neck centre)\n", "neck_length",
                measured.measurements.neckLength, "", "", after.measurements.neckLength);
    const Vec3 c = after.headCenter;
    std::printf("  %-17s (%.3f, %.3f, %.3f) m in the HMD's frame, moved (%s, %s, %s) from the measured\n", "head_center",
                c.x, c.y, c.z, signedCm(now.headCenter.x).c_str(), signedCm(now.headCenter.y).c_str(),
                signedCm(now.headCenter.z).c_str());
    std::printf("  %-17s %7.3f m  (the headset's height: not adjusted)\n", "eye_height", after.measurements.eyeHeight);
}

}  // namespace

int runAdjust(const VerbArgs& argv) {
    std::set<std::string> valueFlags = {"--head-center", "--adjustments-of", "--out"};
    for (int k = 0; k < kAdjustedLengthCount; ++k) valueFlags.insert(flagOf(adjustedLengthKey(AdjustedLength(k))));
    const Arguments args(argv, valueFlags, {"--reset"});
    if (args.help()) {
        std::fputs(kAdjustHelp, stdout);
        return 0;
    }
    if (args.positionals().size() != 1) throw UsageError("needs exactly one PROFILE.json");
    if (args.has("--reset") && args.has("--adjustments-of"))
        throw UsageError("--reset and --adjustments-of both say where the changes start: give one");
    const std::string path = args.positionals()[0];
    const Profile before = readProfile(path);
    const MeasuredBody measured = measuredBody(before);

    AdjustmentChange change = before.adjustments ? before.adjustments->change : AdjustmentChange{};
    bool changed = args.has("--reset") || args.has("--adjustments-of");
    if (args.has("--reset")) change = {};
    if (auto other = args.value("--adjustments-of")) {
        const Profile from = readProfile(*other);
        change = from.adjustments ? from.adjustments->change : AdjustmentChange{};
    }
    for (int k = 0; k < kAdjustedLengthCount; ++k) {
        const auto length = static_cast<AdjustedLength>(k);
        const std::string flag = flagOf(adjustedLengthKey(length));
        if (auto v = args.value(flag)) {
            lengthChange(change, length) = metresFrom(flag, *v);
            changed = true;
        }
    }
    if (auto v = args.value("--head-center")) {
        change.headCenter = vectorFrom("--head-center", *v);
        changed = true;
    }
    // Bounds by the flag's name (the library's own message names the profile's key).
    if (const auto fault = findAdjustmentFault(change, measured.measurements)) {
        const bool fromFlag = args.has(flagOf(fault->field));
        throw UsageError((fromFlag ? flagOf(fault->field) + " " + *args.value(flagOf(fault->field))
                                   : "adjustments." + fault->field + " (from " +
                                         args.value("--adjustments-of").value_or(path) + ")") +
                         ": " + fault->message);
    }

    if (!changed) {
        std::printf("adjust: %s, %s\n", path.c_str(),
                    before.adjustments ? "adjusted after calibration" : "as calibration measured it");
        printComparison(before, before);
        return 0;
    }
    // The offsets are taken again for the avatar they name; zero needs none (the measured ones).
    const bool refit = before.offsets && !(change == AdjustmentChange{});
    Skeleton avatar;
    if (refit) avatar = resolveAvatarSkeleton(before.offsets->avatar);
    const Profile after = adjustProfile(before, change, refit ? &avatar : nullptr);
    const std::string out = args.value("--out").value_or(path);
    std::printf("adjust: %s%s\n", path.c_str(),
                refit ? formatText(", offsets taken again for %s (%s)", before.offsets->avatar.c_str(),
                                   before.offsets->method.c_str()).c_str()
                      : (before.offsets ? ", the measured offsets back" : ", no walk-in offsets to take again"));
    printComparison(before, after);
    for (const PlausibilityWarning& w : checkPlausibility(after)) std::printf("%s\n", warningLine(w, out).c_str());
    writeProfile(out, after);
    std::printf("wrote %s%s\n", out.c_str(), after.adjustments ? "" : " (as calibration measured it)");
    return 0;
}

}  // namespace fa
