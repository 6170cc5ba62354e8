#pragma once
// What the headset shows during the live session (`session --xr`), as a scene for the graphics
// plugin to draw from each eye: the room, the mirror, the six devices and, from step 3 on, the
// avatar.
//   steps 1 and 2      the devices (the runtime's roles' colours), before a mirror that stands
//                      in front of where the user first faced; a device lost for longer than
//                      the session's pause rule allows (dropout_watch.h) is not drawn, so the
//                      user sees which one the session waits for;
//   step 4 (walk-in)   the fitted avatar waits in its T-pose at the walk-in spot the session
//                      chose when the step began (walkinSpotBeside, live_calibration.h:
//                      beside the user, facing the mirror as they do);
//   calibrated         the avatar on the user, posed from the devices by the pose solver with
//                      the measured walk-in offsets, before a mirror in front of where they
//                      faced at the walk-in press (as step4_walkin_mirror.png shows it), or,
//                      with --profile, where they faced when the exercises began.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "avatar.h"
#include "calibration_flow.h"
#include "live_calibration.h"  // walkinSpotBeside
#include "panel_layout.h"
#include "pose_solver.h"
#include "recording.h"
#include "scene.h"
#include "skinning.h"
#include "stage_scene.h"

namespace fa {

class LiveStage {
public:
    // devices: the session's, in UserPath order (xr_device_source.h), which is BodyPart's.
    // springBones: the avatar's spring bones swing on the posed avatar (--spring-bones).
    LiveStage(const Avatar& avatar, std::string avatarName, std::vector<RecordedDevice> devices, bool springBones);
    ~LiveStage();

    // Each device holds its latest pose.
    void addFrame(const Frame& frame);
    // Where the avatar waits in step 4 (the flow's `walkin_spot`); the stage origin facing -Z,
    // the format's default, until set.
    void setWalkinSpot(const WalkinSpot& spot) { spot_ = spot; }
    // Once calibration is done (or, with --profile, once the exercises begin): the profile
    // coupled to the avatar (coupleAvatar), whose roles name the session's devices; the mirror
    // stands before `facing` from then on (the HMD at the walk-in press, or where the exercises
    // began). `method`: how the avatar is fitted (the study's uniform conditions, `study --xr`).
    // Throws InputError where the profile cannot drive the avatar.
    void calibrated(const Profile& profile, const Vec3& wristOffset, const Pose& facing,
                    ScalingMethod method = ScalingMethod::Fitted);
    // What the stage holds now, for any camera (the eyes, the spectator window's mirror and
    // top view). Nothing before the HMD has been seen.
    struct Moment {
        PerBodyPart<Pose> devices;                 // stage space, by UserPath (BodyPart's order)
        std::array<bool, kBodyPartCount> shown{};  // seen, and not lost now
        Pose facing;                               // the mirror stands in front of it
        std::vector<glm::mat4> palette;            // the avatar's; empty for none
    };
    // While the headset's avatar chooser is open (xr_chooser.h): the avatar in use stands in its
    // rest pose and its own proportions beside where the user first stood (walkinSpotBeside), so
    // that the mirror shows the choice.
    void setPreview(bool on) { preview_ = on; }
    // The avatar object given at construction holds another avatar now (the chooser's): its
    // name, for step 4's fitting.
    void avatarChanged(std::string name) {
        avatarName_ = std::move(name);
        waiting_.clear();
        waitingTop_.reset();
    }
    // flow: nullptr where the session skipped calibration (--profile).
    std::optional<Moment> moment(const CalibrationFlow* flow);
    // Step 4's top view (panel_layout.h's WalkinTopViewScene): the waiting avatar from above
    // and the user's devices seen now. Nothing outside step 4, or before moment() made the
    // waiting avatar.
    std::optional<WalkinTopViewScene> walkinTopView(const CalibrationFlow* flow) const;
    // The moment from one of stage_scene.h's cameras, with only the shown devices.
    static render::Shot shotOf(const Moment& moment, render::View view, double aspect);

private:
    const Avatar& avatar_;
    std::string avatarName_;
    std::vector<RecordedDevice> devices_;
    std::array<std::optional<Pose>, kBodyPartCount> latest_;  // by UserPath
    std::array<double, kBodyPartCount> seenAt_{};             // seconds, Frame::time's clock
    double now_ = 0;                                          // the last frame's time
    std::optional<Pose> firstFacing_;
    WalkinSpot spot_;
    std::vector<glm::mat4> waiting_;  // the waiting avatar's palette, made once
    std::optional<WalkinTopViewScene> waitingTop_;  // its top view's avatar part, made with it
    bool preview_ = false;
    bool springBones_;
    // Calibrated: the solver, the palette's constant part, the device of each role.
    struct Posed;
    std::unique_ptr<Posed> posed_;
};

}  // namespace fa
