#include "recording.h"

namespace fa {

const char* deviceKindName(DeviceKind kind) {
    switch (kind) {
        case DeviceKind::Hmd: return "hmd";
        case DeviceKind::Controller: return "controller";
        case DeviceKind::Tracker: return "tracker";
    }
    return "?";
}

}  // namespace fa
