#include "joints_csv.h"

#include <algorithm>
#include <cmath>

#include "atomic_file.h"
#include "error.h"
#include "text_fields.h"

namespace fa {

namespace {

const HumanBone kAlways[] = {
    HumanBone::Hips, HumanBone::Spine, HumanBone::Chest, HumanBone::Neck, HumanBone::Head,
    HumanBone::LeftUpperArm, HumanBone::LeftLowerArm, HumanBone::LeftHand,
    HumanBone::RightUpperArm, HumanBone::RightLowerArm, HumanBone::RightHand,
    HumanBone::LeftUpperLeg, HumanBone::LeftLowerLeg, HumanBone::LeftFoot,
    HumanBone::RightUpperLeg, HumanBone::RightLowerLeg, HumanBone::RightFoot};
const HumanBone kWherePresent[] = {HumanBone::UpperChest, HumanBone::LeftShoulder, HumanBone::RightShoulder,
                                   HumanBone::LeftToes, HumanBone::RightToes};

}  // namespace

std::vector<HumanBone> jointsCsvBones(const Skeleton& skeleton) {
    std::vector<HumanBone> bones(std::begin(kAlways), std::end(kAlways));
    for (HumanBone b : kWherePresent)
        if (skeleton.has(b)) bones.push_back(b);
    return bones;
}

int JointsTable::jointIndex(std::string_view name) const {
    for (size_t j = 0; j < joints.size(); ++j)
        if (joints[j] == name) return static_cast<int>(j);
    return -1;
}

int JointsTable::sampleAt(double time) const {
    auto it = std::lower_bound(times.begin(), times.end(), time - 1e-6);
    if (it == times.end() || std::abs(*it - time) > 1e-6) return -1;
    return static_cast<int>(it - times.begin());
}

JointsTable parseJointsCsv(std::string_view text, const std::string& sourceName) {
    JointsTable table;
    size_t lineNumber = 0;
    auto fail = [&](const std::string& what) -> InputError {
        return InputError(sourceName + ":" + std::to_string(lineNumber) + ": " + what);
    };
    std::vector<bool> filled;  // of the sample being read
    auto closeSample = [&] {
        if (table.times.empty()) return;
        if (table.times.size() == 1) {
            filled.assign(table.joints.size(), true);
            return;
        }
        for (size_t j = 0; j < filled.size(); ++j)
            if (!filled[j])
                throw fail("sample at time " + numberText(table.times.back()) + " has no row for '" +
                           table.joints[j] + "'");
    };
    bool headerSeen = false;
    while (!text.empty()) {
        const size_t end = text.find('\n');
        std::string_view line = text.substr(0, end);
        text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
        ++lineNumber;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (trimBlanks(line).empty()) continue;
        if (!headerSeen) {
            if (line != "time,joint,x,y,z") throw fail("expected the header 'time,joint,x,y,z', found " + inQuotes(line));
            headerSeen = true;
            continue;
        }
        const std::vector<std::string_view> f = splitFields(line, ',');
        if (f.size() != 5) throw fail("expected time,joint,x,y,z, found " + inQuotes(line));
        const std::optional<double> time = parseFiniteNumber(f[0]);
        if (!time) throw fail(notFiniteMessage("time", f[0]));
        if (f[1].empty() || containsBlank(f[1])) throw fail("joint " + inQuotes(f[1]) + " is not a name");
        Vec3 p;
        for (int i = 0; i < 3; ++i) {
            const std::optional<double> v = parseFiniteNumber(f[2 + i]);
            if (!v) throw fail(notFiniteMessage(i == 0 ? "x" : i == 1 ? "y" : "z", f[2 + i]));
            p[i] = *v;
        }
        if (table.times.empty() || *time != table.times.back()) {
            if (!table.times.empty() && *time < table.times.back())
                throw fail("time " + numberText(*time) + " is before the previous sample's " +
                           numberText(table.times.back()));
            closeSample();
            table.times.push_back(*time);
            table.positions.emplace_back(table.joints.size(), Vec3(0.0));
            filled.assign(table.joints.size(), false);
        }
        const std::string name(f[1]);
        int j = table.jointIndex(name);
        if (table.times.size() == 1) {
            if (j >= 0) throw fail("joint '" + name + "' twice at time " + numberText(*time));
            table.joints.push_back(name);
            table.positions.back().push_back(p);
            continue;
        }
        if (j < 0) throw fail("joint '" + name + "' is not in the first sample");
        if (filled[j]) throw fail("joint '" + name + "' twice at time " + numberText(*time));
        filled[j] = true;
        table.positions.back()[j] = p;
    }
    if (!headerSeen) throw InputError(sourceName + ": empty, expected the header 'time,joint,x,y,z'");
    closeSample();
    if (table.times.empty()) throw InputError(sourceName + ": no samples after the header");
    return table;
}

JointsTable readJointsCsv(const std::filesystem::path& path) {
    return parseJointsCsv(readWholeFile(path), path.string());
}

}  // namespace fa
