// VRM's spring bones into the engine's SpringBones (spring_bones.h): VRM 0.x
// extensions.VRM.secondaryAnimation and VRM 1.0 extensions.VRMC_springBone, both into the
// avatar's model space. What is refused, and why, is in avatar_gltf.h; the step is
// spring_bone_job.h.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "avatar_gltf_detail.h"

namespace fa::gltf_detail {
namespace {

using tinygltf::Value;

// UniVRM's rule for a VRM 0.x joint with no child: its tail lies this far on along the bone
// from its parent, so the end joint of a hair strand still swings.
constexpr double kVrm0EndTailMetres = 0.07;
// A spring bone shorter than this has no direction to swing in: a tenth of a millimetre is
// far below any hair strand or skirt panel.
constexpr double kShortestSpringMetres = 1e-4;
// The largest magnitude of any number read (a stiffness, a radius, an offset's coordinate): far
// beyond any avatar's, and well inside float, to which the step rounds them.
constexpr double kLargestNumber = 1e6;

class Reader {
public:
    Reader(const tinygltf::Model& model, const NodeGraph& graph, const std::vector<int>& jointOfNode,
           const glm::dmat4& toModel, const Skeleton& skeleton, const std::vector<glm::dmat4>& jointModel,
           const std::string& source)
        : model_(model), graph_(graph), jointOfNode_(jointOfNode), toModel_(toModel), skeleton_(skeleton),
          jointModel_(jointModel), source_(source), givenAt_(jointModel.size()) {
        // The joints the pose solver places (the humanoid bones and every joint above one): a
        // spring there would swing the body itself.
        posed_.assign(skeleton.joints.size(), false);
        boneBelow_.assign(skeleton.joints.size(), -1);
        for (int b = 0; b < kHumanBoneCount; ++b)
            for (int j = skeleton.bone[b]; j >= 0 && !posed_[j]; j = skeleton.joints[j].parent) {
                posed_[j] = true;
                boneBelow_[j] = b;
            }
    }

    void readVrm0(const Value& secondary);
    void readVrm1(const Value& springBone);
    SpringBones done() {
        std::sort(out_.joints.begin(), out_.joints.end(),
                  [](const SpringJoint& a, const SpringJoint& b) { return a.joint < b.joint; });
        return std::move(out_);
    }

private:
    [[noreturn]] void refuse(const std::string& where, const std::string& what) const { fail(source_, where + ": " + what); }

    // A finite number >= low (and <= high), `fallback` where absent.
    double number(const Value& object, const char* key, double fallback, const std::string& where, double low,
                  double high = kLargestNumber) const {
        const Value* v = member(object, key);
        if (v == nullptr) return fallback;
        if (!v->IsNumber()) refuse(where + "." + key, "not a number");
        const double x = v->GetNumberAsDouble();
        if (!std::isfinite(x)) refuse(where + "." + key, "not finite");
        if (x < low || x > high) {
            char text[96];
            if (x < low) std::snprintf(text, sizeof text, "%g is below %g", x, low);
            else std::snprintf(text, sizeof text, "%g is outside %g to %g", x, low, high);
            refuse(where + "." + key, text);
        }
        return x;
    }

    glm::dvec3 vector(const Value& object, const char* key, glm::dvec3 fallback, const std::string& where) const {
        const Value* v = member(object, key);
        if (v == nullptr) return fallback;
        glm::dvec3 out;
        if (!readVector(*v, out)) refuse(where + "." + key, "not three numbers");
        if (!std::isfinite(out.x) || !std::isfinite(out.y) || !std::isfinite(out.z)) refuse(where + "." + key, "not finite");
        if (glm::any(glm::greaterThan(glm::abs(out), glm::dvec3(kLargestNumber))))
            refuse(where + "." + key, "a coordinate beyond 1e6");
        return out;
    }

    int node(const Value* v, const std::string& where) const {
        if (v == nullptr || !v->IsInt()) refuse(where, "no integer node");
        const int n = v->GetNumberAsInt();
        if (n < 0 || n >= static_cast<int>(model_.nodes.size()))
            refuse(where, "node " + std::to_string(n) + " does not exist");
        return n;
    }

    const Value& array(const Value& object, const char* key, const std::string& where) const {
        static const Value kNone{Value::Array{}};
        const Value* v = member(object, key);
        if (v == nullptr) return kNone;
        if (!v->IsArray()) refuse(where + "." + key, "not an array");
        return *v;
    }

    // How a spring joint swings, as a VRM 0.x bone group and a VRM 1.0 joint both give it: the
    // same fields but for stiffness's spelling, and defaults of their own where one is absent.
    struct SwingFields {
        const char* stiffnessKey;
        double dragForce, hitRadius;  // the defaults (stiffness 1, gravity 0 along -Y in both)
    };
    void readSwing(const Value& object, const std::string& where, const SwingFields& fields, SpringJoint& out) const {
        out.stiffness = static_cast<float>(number(object, fields.stiffnessKey, 1.0, where, 0.0));
        out.gravityPower = static_cast<float>(number(object, "gravityPower", 0.0, where, 0.0));
        out.dragForce = static_cast<float>(number(object, "dragForce", fields.dragForce, where, 0.0, 1.0));
        out.hitRadius = static_cast<float>(number(object, "hitRadius", fields.hitRadius, where, 0.0));
        const glm::dvec3 gravity = glm::dmat3(toModel_) * vector(object, "gravityDir", {0, -1, 0}, where);
        out.gravityDir = glm::length(gravity) > 0 ? glm::vec3(glm::normalize(gravity)) : glm::vec3(0.0f);
    }

    glm::dvec3 modelPosition(int n) const { return glm::dvec3(toModel_ * graph_.global[n][3]); }

    // The nearest joint at or above node n, or -1.
    int jointAtOrAbove(int n) const {
        for (; n >= 0; n = graph_.parent[n])
            if (jointOfNode_[n] >= 0) return jointOfNode_[n];
        return -1;
    }

    // A point given in node n's frame (file units), into the rest frame of the joint it moves with.
    glm::vec3 inJointFrame(int n, int joint, const glm::dvec3& local) const {
        return glm::vec3(glm::inverse(jointModel_[joint]) * (toModel_ * graph_.global[n] * glm::dvec4(local, 1.0)));
    }

    // The joint node n as a simulated joint of `where`, its tail at model-space `tail`.
    SpringJoint& addJoint(int n, const glm::dvec3& tail, const std::string& where);

    // A collider into out_.colliders; `where` names it.
    void addCollider(int n, const glm::dvec3& offset, double radius, const glm::dvec3* capsuleTail,
                     const std::string& where);

    // The collider lists of the springs' collider groups, merged into out_.jointColliders; sets
    // the range of every joint from `firstJoint` on.
    void attachColliders(const Value& groups, const std::vector<std::vector<int>>& groupColliders, size_t firstJoint,
                         const std::string& where);

    const tinygltf::Model& model_;
    const NodeGraph& graph_;
    const std::vector<int>& jointOfNode_;
    const glm::dmat4& toModel_;
    const Skeleton& skeleton_;
    const std::vector<glm::dmat4>& jointModel_;
    std::vector<bool> posed_;    // per joint: a humanoid bone or above one
    std::vector<int> boneBelow_; // per posed joint: a humanoid bone at or below it
    const std::string& source_;
    std::vector<std::string> givenAt_;  // per skeleton joint: where it was made a spring joint
    SpringBones out_;
};

SpringJoint& Reader::addJoint(int n, const glm::dvec3& tail, const std::string& where) {
    const int j = jointOfNode_[n];
    if (j < 0) refuse(where, describeNode(model_, n) + " is not a joint of the skeleton (no skin uses it), so nothing it moves is drawn");
    if (!givenAt_[j].empty())
        refuse(where, describeNode(model_, n) + " is a spring joint already, at " + givenAt_[j] +
                          " (a joint moved by two springs, or a chain that loops)");
    if (posed_[j])
        refuse(where, describeNode(model_, n) + " is " +
                          (skeleton_.bone[boneBelow_[j]] == j ? "humanoid bone " : "above humanoid bone ") +
                          humanBoneName(static_cast<HumanBone>(boneBelow_[j])) +
                          ", which the pose solver places: a spring there would swing the body");
    givenAt_[j] = where;
    SpringJoint s;
    s.joint = j;
    s.tail = glm::vec3(glm::inverse(jointModel_[j]) * glm::dvec4(tail, 1.0));
    if (!(glm::length(glm::dvec3(s.tail)) >= kShortestSpringMetres))
        refuse(where, describeNode(model_, n) + ": a spring bone of zero length (its tail is at the joint)");
    out_.joints.push_back(s);
    return out_.joints.back();
}

void Reader::addCollider(int n, const glm::dvec3& offset, double radius, const glm::dvec3* capsuleTail,
                         const std::string& where) {
    SpringCollider c;
    c.joint = jointAtOrAbove(n);
    if (c.joint < 0) refuse(where, describeNode(model_, n) + " is not at or below a joint of the skeleton");
    c.offset = inJointFrame(n, c.joint, offset);
    c.tail = capsuleTail ? inJointFrame(n, c.joint, *capsuleTail) : c.offset;
    c.capsule = capsuleTail != nullptr;
    c.radius = static_cast<float>(radius);
    out_.colliders.push_back(c);
}

void Reader::attachColliders(const Value& groups, const std::vector<std::vector<int>>& groupColliders,
                             size_t firstJoint, const std::string& where) {
    const int first = static_cast<int>(out_.jointColliders.size());
    for (size_t g = 0; g < groups.ArrayLen(); ++g) {
        const Value& v = groups.Get(static_cast<int>(g));
        const std::string at = where + ".colliderGroups[" + std::to_string(g) + "]";
        if (!v.IsInt() || v.GetNumberAsInt() < 0 || v.GetNumberAsInt() >= static_cast<int>(groupColliders.size()))
            refuse(at, "names no collider group of the file");
        for (int c : groupColliders[v.GetNumberAsInt()])
            if (std::find(out_.jointColliders.begin() + first, out_.jointColliders.end(), c) == out_.jointColliders.end())
                out_.jointColliders.push_back(c);
    }
    for (size_t j = firstJoint; j < out_.joints.size(); ++j) {
        out_.joints[j].firstCollider = first;
        out_.joints[j].colliderCount = static_cast<int>(out_.jointColliders.size()) - first;
    }
}

// VRM 0.x: boneGroups name root bones; every joint below a root swings, its tail its first
// child, or for an end joint kVrm0EndTailMetres on. Collider offsets are stored with z
// negated (UniVRM writes Unity's left-handed vectors there), so z is turned back here.
void Reader::readVrm0(const Value& secondary) {
    const std::string base = "extensions.VRM.secondaryAnimation";
    std::vector<std::vector<int>> groupColliders;
    const Value& groups = array(secondary, "colliderGroups", base);
    for (size_t g = 0; g < groups.ArrayLen(); ++g) {
        const std::string where = base + ".colliderGroups[" + std::to_string(g) + "]";
        const Value& group = groups.Get(static_cast<int>(g));
        const int n = node(member(group, "node"), where + ".node");
        groupColliders.emplace_back();
        const Value& colliders = array(group, "colliders", where);
        for (size_t c = 0; c < colliders.ArrayLen(); ++c) {
            const std::string at = where + ".colliders[" + std::to_string(c) + "]";
            const Value& collider = colliders.Get(static_cast<int>(c));
            glm::dvec3 offset = vector(collider, "offset", glm::dvec3(0.0), at);
            offset.z = -offset.z;
            groupColliders.back().push_back(static_cast<int>(out_.colliders.size()));
            addCollider(n, offset, number(collider, "radius", 0.0, at, 0.0), nullptr, at);
        }
    }
    const Value& boneGroups = array(secondary, "boneGroups", base);
    for (size_t b = 0; b < boneGroups.ArrayLen(); ++b) {
        const std::string where = base + ".boneGroups[" + std::to_string(b) + "]";
        const Value& group = boneGroups.Get(static_cast<int>(b));
        SpringJoint params;
        // UniVRM's defaults where a field is absent; "stiffiness" is the spec's own spelling.
        readSwing(group, where, {"stiffiness", 0.4, 0.02}, params);
        if (const Value* c = member(group, "center"); c && !(c->IsInt() && c->GetNumberAsInt() == -1))
            params.center = jointAtOrAbove(node(c, where + ".center"));
        const Value* bones = member(group, "bones");
        if (bones == nullptr || !bones->IsArray() || bones->ArrayLen() == 0)
            refuse(where + ".bones", "missing or empty: a bone group with nothing to swing");
        const size_t first = out_.joints.size();
        for (size_t r = 0; r < bones->ArrayLen(); ++r) {
            const std::string at = where + ".bones[" + std::to_string(r) + "]";
            std::vector<int> stack{node(&bones->Get(static_cast<int>(r)), at)};
            while (!stack.empty()) {
                const int n = stack.back();
                stack.pop_back();
                const std::vector<int>& children = model_.nodes[n].children;
                glm::dvec3 tail;
                if (!children.empty()) {
                    tail = modelPosition(children.front());
                } else {
                    const int parent = graph_.parent[n];
                    const glm::dvec3 along = parent < 0 ? glm::dvec3(0.0) : modelPosition(n) - modelPosition(parent);
                    tail = modelPosition(n) + (glm::length(along) > 0 ? kVrm0EndTailMetres * glm::normalize(along) : along);
                }
                SpringJoint& s = addJoint(n, tail, at + (n == bones->Get(static_cast<int>(r)).GetNumberAsInt()
                                                             ? std::string()
                                                             : " (below it, " + describeNode(model_, n) + ")"));
                const int j = s.joint;
                s = params;
                s.joint = j;
                s.tail = glm::vec3(glm::inverse(jointModel_[j]) * glm::dvec4(tail, 1.0));
                for (auto it = children.rbegin(); it != children.rend(); ++it)
                    if (jointOfNode_[*it] >= 0) stack.push_back(*it);
            }
        }
        attachColliders(array(group, "colliderGroups", where), groupColliders, first, where);
    }
}

// VRM 1.0: each spring lists its joints root first, each an ancestor of the next; each joint
// but the last swings with its own parameters, its tail the next joint (the last is the
// chain's tail only, as the specification has it).
void Reader::readVrm1(const Value& springBone) {
    const std::string base = "extensions.VRMC_springBone";
    const Value& colliders = array(springBone, "colliders", base);
    for (size_t c = 0; c < colliders.ArrayLen(); ++c) {
        const std::string where = base + ".colliders[" + std::to_string(c) + "]";
        const Value& collider = colliders.Get(static_cast<int>(c));
        const int n = node(member(collider, "node"), where + ".node");
        const Value* shape = member(collider, "shape");
        const Value* sphere = shape ? member(*shape, "sphere") : nullptr;
        const Value* capsule = shape ? member(*shape, "capsule") : nullptr;
        if (sphere == nullptr && capsule == nullptr) refuse(where + ".shape", "neither a sphere nor a capsule");
        const std::string at = where + (sphere ? ".shape.sphere" : ".shape.capsule");
        const Value& s = sphere ? *sphere : *capsule;
        const glm::dvec3 offset = vector(s, "offset", glm::dvec3(0.0), at);
        const double radius = number(s, "radius", 0.0, at, 0.0);
        if (sphere) {
            addCollider(n, offset, radius, nullptr, at);
        } else {
            const glm::dvec3 tail = vector(s, "tail", glm::dvec3(0.0), at);
            addCollider(n, offset, radius, &tail, at);
        }
    }
    std::vector<std::vector<int>> groupColliders;
    const Value& groups = array(springBone, "colliderGroups", base);
    for (size_t g = 0; g < groups.ArrayLen(); ++g) {
        const std::string where = base + ".colliderGroups[" + std::to_string(g) + "]";
        const Value& list = array(groups.Get(static_cast<int>(g)), "colliders", where);
        groupColliders.emplace_back();
        for (size_t c = 0; c < list.ArrayLen(); ++c) {
            const Value& v = list.Get(static_cast<int>(c));
            if (!v.IsInt() || v.GetNumberAsInt() < 0 || v.GetNumberAsInt() >= static_cast<int>(out_.colliders.size()))
                refuse(where + ".colliders[" + std::to_string(c) + "]", "names no collider of the file");
            groupColliders.back().push_back(v.GetNumberAsInt());
        }
    }
    const Value& springs = array(springBone, "springs", base);
    for (size_t s = 0; s < springs.ArrayLen(); ++s) {
        const std::string where = base + ".springs[" + std::to_string(s) + "]";
        const Value& spring = springs.Get(static_cast<int>(s));
        const Value* joints = member(spring, "joints");
        if (joints == nullptr || !joints->IsArray() || joints->ArrayLen() == 0)
            refuse(where + ".joints", "missing or empty: a spring with nothing to swing");
        int center = -1;
        if (const Value* c = member(spring, "center")) center = jointAtOrAbove(node(c, where + ".center"));
        std::vector<int> nodes;
        for (size_t k = 0; k < joints->ArrayLen(); ++k) {
            const std::string at = where + ".joints[" + std::to_string(k) + "]";
            const int n = node(member(joints->Get(static_cast<int>(k)), "node"), at + ".node");
            if (!nodes.empty()) {
                int up = graph_.parent[n];
                while (up >= 0 && up != nodes.back()) up = graph_.parent[up];
                if (up < 0)
                    refuse(at, describeNode(model_, n) + " is not below the joint before it, " +
                                   describeNode(model_, nodes.back()));
            }
            nodes.push_back(n);
        }
        const size_t first = out_.joints.size();
        for (size_t k = 0; k + 1 < nodes.size(); ++k) {
            const std::string at = where + ".joints[" + std::to_string(k) + "]";
            const Value& joint = joints->Get(static_cast<int>(k));
            SpringJoint& j = addJoint(nodes[k], modelPosition(nodes[k + 1]), at);
            readSwing(joint, at, {"stiffness", 0.5, 0.0}, j);
            j.center = center;
        }
        // The last joint is a tail only; still, it must be a node, checked above, and its own
        // parameters, where given, must be sane like the others'.
        const std::string last = where + ".joints[" + std::to_string(nodes.size() - 1) + "]";
        const Value& tail = joints->Get(static_cast<int>(nodes.size() - 1));
        for (const char* key : {"stiffness", "gravityPower", "hitRadius"}) number(tail, key, 0.0, last, 0.0);
        number(tail, "dragForce", 0.0, last, 0.0, 1.0);
        vector(tail, "gravityDir", glm::dvec3(0.0), last);
        attachColliders(array(spring, "colliderGroups", where), groupColliders, first, where);
    }
}

}  // namespace

SpringBones readSpringBones(const tinygltf::Model& model, const NodeGraph& graph, const std::vector<int>& jointOfNode,
                            const glm::dmat4& toModel, const Skeleton& skeleton,
                            const std::vector<glm::dmat4>& jointModel, const std::string& source) {
    Reader reader(model, graph, jointOfNode, toModel, skeleton, jointModel, source);
    if (const Value* vrm1 = extension(model, "VRMC_springBone")) {
        if (!vrm1->IsObject()) fail(source, "extensions.VRMC_springBone is not an object");
        reader.readVrm1(*vrm1);
    } else if (const Value* vrm0 = extension(model, "VRM")) {
        if (const Value* secondary = member(*vrm0, "secondaryAnimation")) {
            if (!secondary->IsObject()) fail(source, "extensions.VRM.secondaryAnimation is not an object");
            reader.readVrm0(*secondary);
        }
    }
    return reader.done();
}

}  // namespace fa::gltf_detail
