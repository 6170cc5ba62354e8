#include "profile_io.h"

#include <climits>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "atomic_file.h"
#include "error.h"
#include "profile_adjustment.h"
#include "recording_io.h"
#include "text_fields.h"

namespace fa {
namespace {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

constexpr std::string_view kFormat = "fitted-avatars profile v1";

struct MeasurementField {
    const char* key;
    double Measurements::*member;
};

// profile-v1.md's order, which formatProfile keeps.
constexpr MeasurementField kMeasurementFields[] = {
    {"eye_height", &Measurements::eyeHeight},
    {"root_height", &Measurements::rootHeight},
    {"left_foot_height", &Measurements::leftFootHeight},
    {"right_foot_height", &Measurements::rightFootHeight},
    {"arm_length_left", &Measurements::armLengthLeft},
    {"arm_length_right", &Measurements::armLengthRight},
    {"leg_length", &Measurements::legLength},
    {"torso_length", &Measurements::torsoLength},
    {"neck_length", &Measurements::neckLength},
    {"eyes_length", &Measurements::eyesLength},
    {"shoulder_width", &Measurements::shoulderWidth},
};

std::string childPath(const std::string& parent, std::string_view key) {
    return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string elementPath(const std::string& array, size_t index) {
    return array + "[" + std::to_string(index) + "]";
}

// Each reading function takes the value and the field path that names it in messages.
class ProfileReader {
public:
    explicit ProfileReader(const std::string& sourceName) : sourceName_(sourceName) {}

    Profile read(const Json& root) const {
        object(root, "");
        Profile profile;
        std::string format = text(member(root, "", "format"), "format");
        if (format != kFormat) fail("format", inQuotes(format) + " is not '" + std::string(kFormat) + "'");

        const Json& roles = object(member(root, "", "roles"), "roles");
        for (int part = 0; part < kBodyPartCount; ++part) {
            const char* name = bodyPartName(static_cast<BodyPart>(part));
            std::string path = childPath("roles", name);
            profile.roles[part] = deviceId(member(roles, "roles", name), path);
            for (int earlier = 0; earlier < part; ++earlier) {
                if (profile.roles[earlier] == profile.roles[part])
                    fail(path, inQuotes(profile.roles[part]) + " is also roles." +
                                   bodyPartName(static_cast<BodyPart>(earlier)));
            }
        }

        profile.measurements = measurements(member(root, "", "measurements"), "measurements");
        profile.joints = joints(member(root, "", "joints"), "joints");
        profile.headCenter = vec3(member(root, "", "head_center"), "head_center");
        if (root.contains("hips")) profile.hips = hips(root["hips"], "hips");
        if (root.contains("fit")) readFits(root["fit"], "fit", profile);
        if (root.contains("tpose")) profile.tpose = tpose(root["tpose"], "tpose");
        if (root.contains("walkin")) profile.walkin = walkin(root["walkin"], "walkin");
        if (root.contains("offsets")) profile.offsets = offsets(root["offsets"], "offsets");
        if (root.contains("adjustments")) profile.adjustments = adjustments(root["adjustments"], "adjustments");
        return profile;
    }

private:
    [[noreturn]] void fail(const std::string& path, const std::string& fault) const {
        throw InputError(sourceName_ + ": " + (path.empty() ? "" : path + ": ") + fault);
    }

    const Json& member(const Json& object, const std::string& path, const char* key) const {
        auto it = object.find(key);
        if (it == object.end()) fail(childPath(path, key), "missing");
        return *it;
    }

    const Json& object(const Json& value, const std::string& path) const {
        if (!value.is_object()) fail(path, "not a JSON object");
        return value;
    }

    double number(const Json& value, const std::string& path) const {
        if (!value.is_number()) fail(path, std::string("not a number but ") + value.type_name());
        double number = value.get<double>();
        if (!std::isfinite(number)) fail(path, "not a finite number");  // 1e999 reads as inf
        return number;
    }

    std::string text(const Json& value, const std::string& path) const {
        if (!value.is_string()) fail(path, std::string("not a string but ") + value.type_name());
        return value.get<std::string>();
    }

    // Ids come from a recording, where they cannot be empty or hold commas or blanks.
    std::string deviceId(const Json& value, const std::string& path) const {
        std::string id = text(value, path);
        if (id.empty() || containsBlank(id) || id.find(',') != std::string::npos)
            fail(path, inQuotes(id) + " is not a device id");
        return id;
    }

    template <size_t N>
    std::array<double, N> numbers(const Json& value, const std::string& path) const {
        if (!value.is_array() || value.size() != N)
            fail(path, "expected an array of " + std::to_string(N) + " numbers");
        std::array<double, N> out{};
        for (size_t i = 0; i < N; ++i) out[i] = number(value[i], elementPath(path, i));
        return out;
    }

    Vec3 vec3(const Json& value, const std::string& path) const {
        auto [x, y, z] = numbers<3>(value, path);
        return Vec3(x, y, z);
    }

    Quat rotation(const Json& value, const std::string& path) const {
        auto [x, y, z, w] = numbers<4>(value, path);
        if (x == 0 && y == 0 && z == 0 && w == 0) fail(path, "a zero quaternion is no rotation");
        return normalizedFromFile(Quat(w, x, y, z));  // the file has w last, glm first
    }

    Pose pose(const Json& value, const std::string& path) const {
        object(value, path);
        return Pose{vec3(member(value, path, "position"), childPath(path, "position")),
                    rotation(member(value, path, "rotation"), childPath(path, "rotation"))};
    }

    int count(const Json& value, const std::string& path) const {
        if (!value.is_number_integer()) fail(path, "not a whole number");
        if (value.is_number_unsigned() ? value.get<std::uint64_t>() > INT_MAX : value.get<std::int64_t>() < 0)
            fail(path, "not a count between 0 and " + std::to_string(INT_MAX));
        return value.get<int>();
    }

    double numberAt(const Json& object, const std::string& path, const char* key) const {
        return number(member(object, path, key), childPath(path, key));
    }

    Vec3 vec3At(const Json& object, const std::string& path, const char* key) const {
        return vec3(member(object, path, key), childPath(path, key));
    }

    Measurements measurements(const Json& value, const std::string& path) const {
        object(value, path);
        Measurements out;
        for (const MeasurementField& field : kMeasurementFields)
            out.*field.member = numberAt(value, path, field.key);
        return out;
    }

    JointCentres joints(const Json& value, const std::string& path) const {
        object(value, path);
        JointCentres out;
        out.leftShoulder = vec3At(value, path, "left_shoulder");
        out.rightShoulder = vec3At(value, path, "right_shoulder");
        out.neck = vec3At(value, path, "neck");
        if (value.contains("left_hip")) out.leftHip = vec3At(value, path, "left_hip");
        if (value.contains("right_hip")) out.rightHip = vec3At(value, path, "right_hip");
        return out;
    }

    // profile_adjustment.h: the changes (a missing one is no change) and the measured body, whose
    // measurements bound them.
    Adjustments adjustments(const Json& value, const std::string& path) const {
        object(value, path);
        Adjustments out;
        for (int k = 0; k < kAdjustedLengthCount; ++k) {
            const char* key = adjustedLengthKey(static_cast<AdjustedLength>(k));
            if (value.contains(key)) lengthChange(out.change, static_cast<AdjustedLength>(k)) = numberAt(value, path, key);
        }
        if (value.contains("head_center")) out.change.headCenter = vec3At(value, path, "head_center");
        const std::string measuredPath = childPath(path, "measured");
        const Json& measured = object(member(value, path, "measured"), measuredPath);
        MeasuredBody& m = out.measured;
        m.measurements = measurements(member(measured, measuredPath, "measurements"), childPath(measuredPath, "measurements"));
        m.joints = joints(member(measured, measuredPath, "joints"), childPath(measuredPath, "joints"));
        m.headCenter = vec3At(measured, measuredPath, "head_center");
        if (measured.contains("hips")) m.hips = hips(measured["hips"], childPath(measuredPath, "hips"));
        if (measured.contains("standing_off")) m.standingOff = numberAt(measured, measuredPath, "standing_off");
        if (measured.contains("offsets")) m.offsets = offsets(measured["offsets"], childPath(measuredPath, "offsets"));
        if (const auto fault = findAdjustmentFault(out.change, m.measurements))
            fail(childPath(path, fault->field), fault->message);
        return out;
    }

    HipsInRoot hips(const Json& value, const std::string& path) const {
        object(value, path);
        return HipsInRoot{vec3At(value, path, "left_in_root"), vec3At(value, path, "right_in_root"),
                          numberAt(value, path, "left_leg_length"), numberAt(value, path, "right_leg_length")};
    }

    void readFits(const Json& value, const std::string& path, Profile& profile) const {
        object(value, path);
        for (int fit = 0; fit < kFitCount; ++fit) {
            const char* name = fitName(static_cast<FitName>(fit));
            if (!value.contains(name)) continue;
            std::string fitPath = childPath(path, name);
            const Json& summary = object(value[name], fitPath);
            FitSummary f;
            f.points = count(member(summary, fitPath, "points"), childPath(fitPath, "points"));
            f.radius = numberAt(summary, fitPath, "radius");
            f.rms = numberAt(summary, fitPath, "rms");
            f.seconds = numberAt(summary, fitPath, "seconds");
            if (summary.contains("outliers")) f.outliers = count(summary["outliers"], childPath(fitPath, "outliers"));
            if (summary.contains("jumps")) f.jumps = count(summary["jumps"], childPath(fitPath, "jumps"));
            if (summary.contains("centre_std_error")) f.centreStdError = numberAt(summary, fitPath, "centre_std_error");
            if (summary.contains("centre_uncertainty")) f.centreUncertainty = numberAt(summary, fitPath, "centre_uncertainty");
            if (summary.contains("moved_by_symmetry")) f.movedBySymmetry = numberAt(summary, fitPath, "moved_by_symmetry");
            if (summary.contains("unfinished")) f.unfinished = text(summary["unfinished"], childPath(fitPath, "unfinished"));
            profile.fit[fit] = f;
        }
    }

    PerBodyPart<Pose> devicePoses(const Json& value, const std::string& path) const {
        std::string devicesPath = childPath(path, "devices");
        const Json& devices = object(member(value, path, "devices"), devicesPath);
        PerBodyPart<Pose> out;
        for (int part = 0; part < kBodyPartCount; ++part) {
            const char* name = bodyPartName(static_cast<BodyPart>(part));
            out[part] = pose(member(devices, devicesPath, name), childPath(devicesPath, name));
        }
        return out;
    }

    TPoseRecord tpose(const Json& value, const std::string& path) const {
        object(value, path);
        return TPoseRecord{numberAt(value, path, "time"), devicePoses(value, path)};
    }

    Walkin walkin(const Json& value, const std::string& path) const {
        object(value, path);
        Walkin walkin;
        walkin.time = numberAt(value, path, "time");
        auto [x, z, yawDeg] = numbers<3>(member(value, path, "spot"), childPath(path, "spot"));
        walkin.spot = WalkinSpot{x, z, yawDeg};
        walkin.devices = devicePoses(value, path);
        if (value.contains("standing_off")) walkin.standingOff = numberAt(value, path, "standing_off");
        return walkin;
    }

    TrackerOffsets offsets(const Json& value, const std::string& path) const {
        object(value, path);
        TrackerOffsets offsets;
        offsets.avatar = text(member(value, path, "avatar"), childPath(path, "avatar"));
        offsets.method = text(member(value, path, "method"), childPath(path, "method"));
        if (offsets.method != "fitted" && offsets.method != "uniform")
            fail(childPath(path, "method"), inQuotes(offsets.method) + " is not fitted or uniform");
        offsets.root = pose(member(value, path, "root"), childPath(path, "root"));
        offsets.leftFoot = pose(member(value, path, "left_foot"), childPath(path, "left_foot"));
        offsets.rightFoot = pose(member(value, path, "right_foot"), childPath(path, "right_foot"));
        return offsets;
    }

    const std::string& sourceName_;
};

// nlohmann refuses a number too large for a double ("1e999") without saying where it is.
// Parsing again with this handler names the field, as the reader does for every other fault.
class FieldPathTracker : public nlohmann::json_sax<Json> {
public:
    std::string pathOfFailure() const {
        std::string path;
        for (size_t i = 0; i < frames_.size(); ++i) {
            const Frame& frame = frames_[i];
            if (!frame.isArray) {
                path += (i == 0 ? "" : ".") + frame.key;
            } else {
                // The failed value was never started; every enclosing one was.
                size_t element = i + 1 == frames_.size() ? frame.started : frame.started - 1;
                path += "[" + std::to_string(element) + "]";
            }
        }
        return path;
    }

    bool null() override { return value(); }
    bool boolean(bool) override { return value(); }
    bool number_integer(number_integer_t) override { return value(); }
    bool number_unsigned(number_unsigned_t) override { return value(); }
    bool number_float(number_float_t, const string_t&) override { return value(); }
    bool string(string_t&) override { return value(); }
    bool binary(binary_t&) override { return value(); }
    bool start_object(std::size_t) override { return open(false); }
    bool key(string_t& key) override {
        frames_.back().key = key;
        return true;
    }
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override { return open(true); }
    bool end_array() override { return close(); }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

private:
    struct Frame {
        bool isArray;
        size_t started = 0;  // arrays: elements begun so far
        std::string key;     // objects: the current member
    };

    bool value() {
        if (!frames_.empty() && frames_.back().isArray) ++frames_.back().started;
        return true;
    }
    bool open(bool isArray) {
        value();
        frames_.push_back(Frame{isArray, 0, {}});
        return true;
    }
    bool close() {
        frames_.pop_back();
        return true;
    }

    std::vector<Frame> frames_;
};

OrderedJson toJson(const Vec3& v) { return OrderedJson::array({v.x, v.y, v.z}); }

OrderedJson toJson(const Quat& q) { return OrderedJson::array({q.x, q.y, q.z, q.w}); }

OrderedJson toJson(const Pose& pose) {
    OrderedJson out;
    out["position"] = toJson(pose.position);
    out["rotation"] = toJson(pose.rotation);
    return out;
}

OrderedJson toJson(const Measurements& m) {
    OrderedJson out;
    for (const MeasurementField& field : kMeasurementFields) out[field.key] = m.*field.member;
    return out;
}

OrderedJson toJson(const JointCentres& j) {
    OrderedJson out;
    out["left_shoulder"] = toJson(j.leftShoulder);
    out["right_shoulder"] = toJson(j.rightShoulder);
    out["neck"] = toJson(j.neck);
    if (j.leftHip) out["left_hip"] = toJson(*j.leftHip);
    if (j.rightHip) out["right_hip"] = toJson(*j.rightHip);
    return out;
}

OrderedJson toJson(const HipsInRoot& hips) {
    OrderedJson json;
    json["left_in_root"] = toJson(hips.leftInRoot);
    json["right_in_root"] = toJson(hips.rightInRoot);
    json["left_leg_length"] = hips.leftLegLength;
    json["right_leg_length"] = hips.rightLegLength;
    return json;
}

OrderedJson toJson(const TrackerOffsets& offsets) {
    OrderedJson json;
    json["avatar"] = offsets.avatar;
    json["method"] = offsets.method;
    json["root"] = toJson(offsets.root);
    json["left_foot"] = toJson(offsets.leftFoot);
    json["right_foot"] = toJson(offsets.rightFoot);
    return json;
}

OrderedJson toJson(const Adjustments& a) {
    OrderedJson json;
    for (int k = 0; k < kAdjustedLengthCount; ++k)
        json[adjustedLengthKey(static_cast<AdjustedLength>(k))] = lengthChange(a.change, static_cast<AdjustedLength>(k));
    json["head_center"] = toJson(a.change.headCenter);
    OrderedJson& measured = json["measured"];
    measured["measurements"] = toJson(a.measured.measurements);
    measured["joints"] = toJson(a.measured.joints);
    measured["head_center"] = toJson(a.measured.headCenter);
    if (a.measured.hips) measured["hips"] = toJson(*a.measured.hips);
    if (a.measured.standingOff) measured["standing_off"] = *a.measured.standingOff;
    if (a.measured.offsets) measured["offsets"] = toJson(*a.measured.offsets);
    return json;
}

OrderedJson optionalSections(const Profile& profile, OrderedJson out) {
    if (profile.hips) out["hips"] = toJson(*profile.hips);
    for (int fit = 0; fit < kFitCount; ++fit) {
        if (!profile.fit[fit]) continue;
        const FitSummary& summary = *profile.fit[fit];
        OrderedJson& json = out["fit"][fitName(static_cast<FitName>(fit))];
        json["points"] = summary.points;
        json["radius"] = summary.radius;
        json["rms"] = summary.rms;
        json["seconds"] = summary.seconds;
        if (summary.outliers) json["outliers"] = *summary.outliers;
        if (summary.jumps) json["jumps"] = *summary.jumps;
        if (summary.centreStdError) json["centre_std_error"] = *summary.centreStdError;
        if (summary.centreUncertainty) json["centre_uncertainty"] = *summary.centreUncertainty;
        if (summary.movedBySymmetry) json["moved_by_symmetry"] = *summary.movedBySymmetry;
        if (summary.unfinished) json["unfinished"] = *summary.unfinished;
    }
    if (profile.tpose) {
        OrderedJson& json = out["tpose"];
        json["time"] = profile.tpose->time;
        for (int part = 0; part < kBodyPartCount; ++part)
            json["devices"][bodyPartName(static_cast<BodyPart>(part))] = toJson(profile.tpose->devices[part]);
    }
    if (profile.walkin) {
        const Walkin& walkin = *profile.walkin;
        OrderedJson& json = out["walkin"];
        json["time"] = walkin.time;
        json["spot"] = OrderedJson::array({walkin.spot.x, walkin.spot.z, walkin.spot.yawDeg});
        for (int part = 0; part < kBodyPartCount; ++part)
            json["devices"][bodyPartName(static_cast<BodyPart>(part))] = toJson(walkin.devices[part]);
        if (walkin.standingOff) json["standing_off"] = *walkin.standingOff;
    }
    if (profile.offsets) out["offsets"] = toJson(*profile.offsets);
    if (profile.adjustments) out["adjustments"] = toJson(*profile.adjustments);
    return out;
}

}  // namespace

Profile parseProfile(std::string_view json, const std::string& sourceName) {
    Json root;
    try {
        root = Json::parse(json.begin(), json.end());
    } catch (const Json::out_of_range& error) {
        if (error.id != 406) throw InputError(sourceName + ": not valid JSON: " + error.what());
        FieldPathTracker tracker;
        Json::sax_parse(json.begin(), json.end(), &tracker);
        std::string path = tracker.pathOfFailure();
        throw InputError(sourceName + ": " + (path.empty() ? "" : path + ": ") + "not a finite number");
    } catch (const Json::exception& error) {
        // Drop the library's "[json.exception.parse_error.101] " tag; keep line and column.
        std::string_view message = error.what();
        if (size_t tagEnd = message.find("] "); message.starts_with('[') && tagEnd != message.npos)
            message.remove_prefix(tagEnd + 2);
        throw InputError(sourceName + ": not valid JSON: " + std::string(message));
    }
    return ProfileReader(sourceName).read(root);
}

Profile readProfile(const std::filesystem::path& path) {
    return parseProfile(readWholeFile(path), path.string());
}

std::string formatProfile(const Profile& profile) {
    OrderedJson out;
    out["format"] = kFormat;
    for (int part = 0; part < kBodyPartCount; ++part)
        out["roles"][bodyPartName(static_cast<BodyPart>(part))] = profile.roles[part];
    out["measurements"] = toJson(profile.measurements);
    out["joints"] = toJson(profile.joints);
    out["head_center"] = toJson(profile.headCenter);
    out = optionalSections(profile, std::move(out));
    try {
        return out.dump(2) + "\n";
    } catch (const OrderedJson::type_error& error) {
        // dump() refuses strings that are not UTF-8 (roles, the avatar's name).
        throw InputError(std::string("cannot write a profile: ") + error.what());
    }
}

void writeProfile(const std::filesystem::path& path, const Profile& profile) {
    writeFileAtomically(path, formatProfile(profile));
}

}  // namespace fa
