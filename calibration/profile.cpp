#include "profile.h"

namespace fa {

const char* bodyPartName(BodyPart part) {
    switch (part) {
        case BodyPart::Head: return "head";
        case BodyPart::LeftHand: return "left_hand";
        case BodyPart::RightHand: return "right_hand";
        case BodyPart::Root: return "root";
        case BodyPart::LeftFoot: return "left_foot";
        case BodyPart::RightFoot: return "right_foot";
    }
    return "?";
}

const char* fitName(FitName fit) {
    switch (fit) {
        case FitName::LeftShoulder: return "left_shoulder";
        case FitName::RightShoulder: return "right_shoulder";
        case FitName::Neck: return "neck";
        case FitName::LeftHip: return "left_hip";
        case FitName::RightHip: return "right_hip";
    }
    return "?";
}

}  // namespace fa
