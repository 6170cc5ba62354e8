// The VRM parts of avatar_export.h: which version a file is, whether its licence lets it be
// modified, and its lengths in bone frames scaled with the avatar.
#include <string>

#include "avatar_export_detail.h"
#include "error.h"

namespace fa::export_detail {
namespace {

const Json* find(const Json& object, const char* key) {
    if (!object.is_object()) return nullptr;
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
}

const Json* extension(const Json& gltf, const char* name) {
    const Json* extensions = find(gltf, "extensions");
    return extensions ? find(*extensions, name) : nullptr;
}

std::string text(const Json* v) { return v && v->is_string() ? v->get<std::string>() : std::string(); }

// A number member times `scale`; absent or not a number: left alone (the loader's checks have
// already refused a malformed one where it reads it).
void scaleNumber(Json& object, const char* key, double scale) {
    if (!object.is_object()) return;
    const auto it = object.find(key);
    if (it != object.end() && it->is_number()) *it = it->get<double>() * scale;
}

// VRM 1.0's [x, y, z] or VRM 0.x's {"x": .., "y": .., "z": ..}.
void scaleVector(Json& object, const char* key, double scale) {
    if (!object.is_object()) return;
    const auto it = object.find(key);
    if (it == object.end()) return;
    if (it->is_array()) {
        for (Json& c : *it)
            if (c.is_number()) c = c.get<double>() * scale;
    } else if (it->is_object()) {
        for (const char* axis : {"x", "y", "z"}) scaleNumber(*it, axis, scale);
    }
}

// Each element of object[key] (an array), or nothing.
template <typename F>
void forEach(Json& object, const char* key, F f) {
    if (!object.is_object()) return;
    const auto it = object.find(key);
    if (it == object.end() || !it->is_array()) return;
    for (Json& element : *it) f(element);
}

}  // namespace

AvatarFormat formatOf(const Json& gltf) {
    if (extension(gltf, "VRMC_vrm")) return AvatarFormat::Vrm1;
    if (extension(gltf, "VRM")) return AvatarFormat::Vrm0;
    return AvatarFormat::Gltf;
}

void checkLicence(const Json& gltf, AvatarFormat format, const std::string& source) {
    if (format == AvatarFormat::Vrm1) {
        const Json* meta = find(*extension(gltf, "VRMC_vrm"), "meta");
        const Json* modification = meta ? find(*meta, "modification") : nullptr;
        // VRMC_vrm's meta schema: modification is "prohibited" unless it says otherwise.
        const std::string value = modification ? text(modification) : "prohibited";
        if (value == "prohibited")
            throw InputError(source + ": the avatar's licence prohibits modification (VRM 1.0 extensions.VRMC_vrm.meta.modification " +
                             (modification ? "is \"prohibited\"" : "is absent, which VRM 1.0 takes as \"prohibited\"") +
                             "); the fitted avatar would be a modification, so it is not exported");
        return;
    }
    if (format != AvatarFormat::Vrm0) return;
    const Json* meta = find(*extension(gltf, "VRM"), "meta");
    if (!meta) return;
    const std::string licence = text(find(*meta, "licenseName"));
    if (licence == "CC_BY_ND" || licence == "CC_BY_NC_ND")
        throw InputError(source + ": the avatar's licence prohibits modification (VRM 0.x extensions.VRM.meta.licenseName is \"" +
                         licence + "\", no derivatives); the fitted avatar would be a modification, so it is not exported");
    if (licence != "Other") return;
    for (const char* field : {"otherLicenseUrl", "otherPermissionUrl"}) {
        const std::string url = text(find(*meta, field));
        if (url.find("modification=disallow") != std::string::npos)
            throw InputError(source + ": the avatar's licence prohibits modification (VRM 0.x extensions.VRM.meta." + field +
                             " says modification=disallow); the fitted avatar would be a modification, so it is not exported");
    }
}

void scaleVrmLengths(Json& gltf, AvatarFormat format, double scale) {
    if (format == AvatarFormat::Gltf) return;
    Json& extensions = gltf["extensions"];
    if (format == AvatarFormat::Vrm0) {
        Json& vrm = extensions["VRM"];
        if (vrm.contains("firstPerson")) scaleVector(vrm["firstPerson"], "firstPersonBoneOffset", scale);
        if (!vrm.contains("secondaryAnimation")) return;
        Json& secondary = vrm["secondaryAnimation"];
        forEach(secondary, "boneGroups", [&](Json& group) { scaleNumber(group, "hitRadius", scale); });
        forEach(secondary, "colliderGroups", [&](Json& group) {
            forEach(group, "colliders", [&](Json& collider) {
                scaleVector(collider, "offset", scale);
                scaleNumber(collider, "radius", scale);
            });
        });
        return;
    }
    if (format != AvatarFormat::Vrm1) return;
    Json& vrm = extensions["VRMC_vrm"];
    if (vrm.contains("lookAt")) scaleVector(vrm["lookAt"], "offsetFromHeadBone", scale);
    if (!extensions.contains("VRMC_springBone")) return;
    Json& springs = extensions["VRMC_springBone"];
    forEach(springs, "colliders", [&](Json& collider) {
        if (!collider.is_object() || !collider.contains("shape")) return;
        for (const char* kind : {"sphere", "capsule"}) {
            if (!collider["shape"].is_object() || !collider["shape"].contains(kind)) continue;
            Json& shape = collider["shape"][kind];
            scaleVector(shape, "offset", scale);
            scaleVector(shape, "tail", scale);
            scaleNumber(shape, "radius", scale);
        }
    });
    forEach(springs, "springs", [&](Json& spring) {
        forEach(spring, "joints", [&](Json& joint) { scaleNumber(joint, "hitRadius", scale); });
    });
}

}  // namespace fa::export_detail
