#include "vmc_option.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <thread>

#include "usage_error.h"

namespace fa {

std::optional<VmcRequest> vmcRequest(const Arguments& args) {
    const std::optional<std::string> target = args.value(kVmcOption);
    if (!target) {
        if (args.has(kVmcRateOption) || args.has(kVmcUnbundledSwitch))
            throw UsageError(std::string(args.has(kVmcRateOption) ? kVmcRateOption : kVmcUnbundledSwitch) +
                             " shapes the VMC stream: only with --vmc HOST:PORT");
        return std::nullopt;
    }
    VmcRequest r;
    const std::optional<VmcTarget> parsed = parseVmcTarget(*target);
    if (!parsed)
        throw UsageError("--vmc '" + *target + "' is not HOST:PORT (a port 1 to 65535, an IPv6 host in brackets) or default");
    r.target = *parsed;
    r.options.bundled = !args.has(kVmcUnbundledSwitch);
    if (const std::optional<std::string> rate = args.value(kVmcRateOption)) {
        double hz = 0;
        const auto [end, ec] = std::from_chars(rate->data(), rate->data() + rate->size(), hz);
        // A cap of more than 1000 Hz would not be a cap: no source here is faster than 120 Hz.
        if (ec != std::errc() || end != rate->data() + rate->size() || !std::isfinite(hz) || hz <= 0 || hz > 1000)
            throw UsageError(std::string(kVmcRateOption) + " '" + *rate + "' is not a rate in Hz above 0, at most 1000");
        r.options.maxRate = hz;
    }
    return r;
}

namespace {

std::unique_ptr<VmcSender> said(std::unique_ptr<VmcSender> sender, const VmcRequest& request, const char* verb) {
    std::printf("%s: the VMC stream to %s, %s, at most %g Hz\n", verb, sender->describe().c_str(),
                request.options.bundled ? "bundled" : "unbundled", request.options.maxRate);
    std::fflush(stdout);
    return sender;
}

std::function<void(const std::string&)> warnAs(const char* verb) {
    const std::string prefix = std::string("fitted-avatars ") + verb + ": warning: ";
    return [prefix](const std::string& line) { std::fprintf(stderr, "%s%s\n", prefix.c_str(), line.c_str()); };
}

}  // namespace

std::unique_ptr<VmcSender> openVmcSender(const VmcRequest& request, const Skeleton& fitted, const char* verb) {
    return said(std::make_unique<VmcSender>(request.target, fitted, request.options, warnAs(verb)), request, verb);
}

std::unique_ptr<VmcSender> openVmcSender(const VmcRequest& request, const char* verb) {
    return said(std::make_unique<VmcSender>(request.target, request.options, warnAs(verb)), request, verb);
}

void waitForStreamTime(std::chrono::steady_clock::time_point start, double seconds) {
    std::this_thread::sleep_until(start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                              std::chrono::duration<double>(seconds)));
}

}  // namespace fa
