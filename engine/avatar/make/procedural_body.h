#pragma once
// Internal to make-avatar (procedural_avatar.h): where a procedural body's joints are, and its
// shape as a signed distance field (negative inside) built from rounded cones, ellipsoids and
// rounded boxes blended with smooth minima, so that limbs flow into the torso the way bodies do.
// The field also says, for any point on the surface, which joints move it (skin weights) and
// which material covers it. procedural_body.cpp holds the anatomy, procedural_field.cpp the
// evaluation.
#include <array>
#include <vector>

#include "procedural_avatar.h"

namespace fa::procedural {

// Joint positions and landmarks, model space (humanoid.h), rest pose. Index 0 of a pair is the
// avatar's left (-X), 1 its right (+X).
struct BodyLayout {
    AvatarProportions p;
    double scale = 1;  // stature / 1.75 m: the size of details that no proportion names
    Vec3 hips{0.0}, spine{0.0}, spine1{0.0}, spine2{0.0}, neck{0.0}, head{0.0}, headTop{0.0};
    double chinY = 0, navelY = 0, shoulderY = 0;
    Vec3 headCentre{0.0};  // of the cranium
    struct Side {
        double sign = -1;  // -1 left, +1 right
        Vec3 eye{0.0}, clavicle{0.0}, shoulder{0.0}, elbow{0.0}, wrist{0.0};
        std::array<std::array<Vec3, 4>, 5> fingers{};  // thumb, index, middle, ring, pinky; joints 1..4
        Vec3 hip{0.0}, knee{0.0}, ankle{0.0}, ball{0.0}, toeTip{0.0}, heel{0.0};
    };
    std::array<Side, 2> side;
};

BodyLayout layoutBody(const AvatarProportions& p);

// The skeleton's joint indices by role.
struct JointIndices {
    int hips = -1, spine = -1, spine1 = -1, spine2 = -1, neck = -1, head = -1, headTop = -1;
    struct Side {
        int eye = -1, shoulder = -1, arm = -1, foreArm = -1, hand = -1;
        std::array<std::array<int, 4>, 5> fingers{};
        int upLeg = -1, leg = -1, foot = -1, toeBase = -1, toeEnd = -1;
    };
    std::array<Side, 2> side;
    int count = 0;  // joints in the skeleton
};

enum class Material : int { Skin, Shirt, Trousers, Dark };
constexpr int kMaterialCount = 4;

// How a primitive picks the material of the surface nearest to it.
enum class MaterialRule {
    Skin,
    Dark,
    TorsoCloth,  // shirt above the waistband, trousers below
    Sleeve,      // shirt to half way down the upper arm, skin beyond
    LegCloth,    // trousers down to the ankle, shoes below
    Eye,         // dark for the iris and pupil, looking straight ahead; skin (the lids) around
};

struct SkinWeights {
    std::array<int, 4> joint{0, 0, 0, 0};
    std::array<double, 4> weight{1, 0, 0, 0};  // largest first, sum 1, unused ones 0 (joint 0)
};

struct Primitive {
    enum Kind { Cone, Ellipsoid, RoundBox } kind = Cone;
    Vec3 a{0.0}, b{0.0};    // cone: the two ends; ellipsoid and box: the centre in a
    double ra = 0, rb = 0;  // cone: radius at a and at b; box: the rounding of its edges
    Vec3 radii{0.0};        // ellipsoid: semi-axes; box: half extents, rounding included
    double blend = 0;       // smooth-min width with the group so far; 0 for a plain union
    bool carve = false;     // cut away from the group instead of added
    MaterialRule rule = MaterialRule::Skin;
    Vec3 clipNormal{0.0};   // keep only clipNormal . p >= clipOffset (none when zero)
    double clipOffset = 0, clipBlend = 0;

    double distance(const Vec3& p) const;
    Vec3 lo() const;  // box around the primitive
    Vec3 hi() const;
};

// Joints along a polyline: bone k owns the polyline from its start to the next bone's start
// and blends into its neighbours over +-band around each start.
struct Chain {
    static constexpr size_t kMaxPoints = 16;
    std::vector<Vec3> points;   // one start per bone, then the end
    std::vector<int> joints;    // one per bone
    std::vector<double> bands;  // one per bone; the first is unused

    void add(int joint, const Vec3& start, double band);
    void end(const Vec3& at) { points.push_back(at); }
    // Adds `share` times the chain's weights at p to out (indexed by joint).
    void weights(const Vec3& p, double share, std::vector<double>& out) const;
};

struct Group {
    std::vector<Primitive> primitives;
    double join = 0;        // smooth-min width with the body so far
    double sigma = 0.01;    // how fast its share of the skin weights falls off (metres)
    bool floorCut = false;  // the soles: flat on the floor
    bool torso = false;     // its upper chest rides partly on the clavicles
    Chain chain;
    Vec3 lo{0.0}, hi{0.0};  // box around the blended primitives
};

class BodyShape {
public:
    BodyShape(const BodyLayout& layout, const JointIndices& joints);

    double distance(const Vec3& p) const;  // metres, negative inside
    Vec3 gradient(const Vec3& p) const;    // unit outward normal near the surface
    Vec3 boundsMin() const { return lo_; }  // a box around the whole body, model space
    Vec3 boundsMax() const { return hi_; }

    SkinWeights weightsAt(const Vec3& surfacePoint) const;
    Material materialAt(const Vec3& surfacePoint) const;
    const BodyLayout& layout() const { return layout_; }

private:
    double groupDistance(const Group& g, const Vec3& p) const;
    Group& addGroup(double join, double sigma);
    void findBounds();
    std::vector<Group> groups_;
    BodyLayout layout_;
    JointIndices joints_;
    Vec3 lo_{0.0}, hi_{0.0};
};

}  // namespace fa::procedural
