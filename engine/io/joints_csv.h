#pragma once
// JOINTS.csv (cli.md): `time,joint,x,y,z`, one row per joint per sample, stage space, metres,
// joints by VRM humanoid bone name at the point where the bone begins. animate writes it;
// simulate --truth writes the true joints in the same form; evaluate reads those back.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "humanoid.h"

namespace fa {

// The joints JOINTS.csv carries for a skeleton, in cli.md's order: the always-present ones,
// then upperChest, the shoulders and the toes where the skeleton has them.
std::vector<HumanBone> jointsCsvBones(const Skeleton& skeleton);

// A whole JOINTS.csv: every sample has the same joints, in the order of the first sample.
struct JointsTable {
    std::vector<std::string> joints;          // names, as in the file
    std::vector<double> times;                // seconds, strictly increasing
    std::vector<std::vector<Vec3>> positions; // [sample][joint], stage space, metres

    // Index of the joint named `name`, or -1.
    int jointIndex(std::string_view name) const;
    // Index of the sample at `time` (within 1 µs), or -1.
    int sampleAt(double time) const;
};

// Strict: the header, five fields a row, finite numbers, rows of one sample together, times
// increasing, each sample with the first sample's joints, no joint twice. InputError names
// `sourceName`, the line and what is wrong.
JointsTable parseJointsCsv(std::string_view text, const std::string& sourceName);
JointsTable readJointsCsv(const std::filesystem::path& path);

}  // namespace fa
