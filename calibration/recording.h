#pragma once
// What the six devices reported during a session (recording-v1.md), as data. Reading and
// writing the text format is engine/recording_io; calibration only consumes this.
#include <string>
#include <utility>
#include <vector>

#include "pose.h"

namespace fa {

enum class DeviceKind { Hmd, Controller, Tracker };

const char* deviceKindName(DeviceKind kind);  // "hmd", "controller", "tracker"

struct RecordedDevice {
    std::string id;   // stable id from the file (no commas, no spaces)
    DeviceKind kind;
};

struct DeviceSample {
    int device = 0;        // index into Recording::devices
    Pose pose;             // stage space; controllers: grip pose, hmd: view centre
    bool trigger = false;  // controllers only
};

// All devices tracked at one sample time; a device that lost tracking has no entry.
struct Frame {
    double time = 0.0;  // seconds since the start of the recording
    std::vector<DeviceSample> samples;
};

// `# event: TIME NAME [ARGS]`. It applies after every frame whose time is <= its own.
struct RecordingEvent {
    double time = 0.0;
    std::string name;
    std::string args;  // the rest of the line after the name, trimmed
};

// The avatar's place for the walk-in: the floor point under its hips joint and its facing.
// yaw 0 faces -Z; positive yaw turns toward -X (counter-clockwise seen from above).
struct WalkinSpot {
    double x = 0.0;
    double z = 0.0;
    double yawDeg = 0.0;
};

struct Recording {
    // Every `# key: value` line in file order, known keys included, so a rewrite keeps them.
    std::vector<std::pair<std::string, std::string>> metadata;
    Vec3 wristOffset{0.0};  // metres, controller local frame (metadata `wrist_offset`)
    WalkinSpot walkinSpot;  // metadata `walkin_spot`; a `walkin_spot` event overrides it
    std::vector<RecordedDevice> devices;
    std::vector<Frame> frames;          // time non-decreasing, one frame per distinct time
    std::vector<RecordingEvent> events; // file order
};

}  // namespace fa
