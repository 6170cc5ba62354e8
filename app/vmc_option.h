#pragma once
// `--vmc HOST:PORT|default`, `--vmc-unbundled` and `--vmc-rate HZ`, as `animate` and `session`
// take them (app/README.md, "`--vmc`"): read once here so that both verbs mean the same.
#include <chrono>
#include <optional>
#include <memory>

#include "arguments.h"
#include "vmc_sender.h"

namespace fa {

// The options the verbs accept, to add to their Arguments' lists.
inline constexpr const char* kVmcOption = "--vmc";
inline constexpr const char* kVmcRateOption = "--vmc-rate";
inline constexpr const char* kVmcUnbundledSwitch = "--vmc-unbundled";

struct VmcRequest {
    VmcTarget target;
    VmcSendOptions options;
};

// nullopt without --vmc. UsageError naming the value for a malformed HOST:PORT or rate, and for
// --vmc-rate or --vmc-unbundled without --vmc.
std::optional<VmcRequest> vmcRequest(const Arguments& args);

// The sender for the fitted skeleton; its one warning goes to standard error, named by verb.
std::unique_ptr<VmcSender> openVmcSender(const VmcRequest& request, const Skeleton& fitted, const char* verb);
// The same before there is a fitted skeleton (a session): VmcSender::setSkeleton later.
std::unique_ptr<VmcSender> openVmcSender(const VmcRequest& request, const char* verb);

// A stream paced in real time (animate --vmc, the headless sessions' --vmc): waits until
// `seconds` after `start` on the wall clock, the stream's time from its first sample.
void waitForStreamTime(std::chrono::steady_clock::time_point start, double seconds);

}  // namespace fa
