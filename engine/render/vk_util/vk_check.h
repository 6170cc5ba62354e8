#pragma once
// One way to report a failed Vulkan call, as hello_xr reports an XrResult: the result's name and
// the call that returned it ("VkResult failure [VK_ERROR_OUT_OF_DEVICE_MEMORY] Origin:
// vkAllocateMemory"). Inside the renderer a failure throws GpuError; the builders catch it at
// their boundary and hand back an error with the reason, never a half-built object.
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

#include <vulkan/vulkan.h>

namespace fa::render {

// A failure of the GPU or of its driver: exit status 1 for a verb, not bad input.
class GpuError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

const char* vkResultName(VkResult result);

// Throws GpuError unless result is VK_SUCCESS; VK_ERROR_DEVICE_LOST's message also says what
// it means for the user.
void vkCheck(VkResult result, const char* origin);

// What a builder returns: the built object, or the reason it could not be built.
template <class T>
class Built {
public:
    static Built ok(T value) { return Built(std::move(value)); }
    static Built fail(std::string reason) { return Built(Reason{std::move(reason)}); }

    explicit operator bool() const { return std::holds_alternative<T>(state_); }
    T& value() { return std::get<T>(state_); }
    const std::string& error() const { return std::get<Reason>(state_).text; }

private:
    struct Reason {
        std::string text;
    };
    explicit Built(T value) : state_(std::move(value)) {}
    explicit Built(Reason reason) : state_(std::move(reason)) {}
    std::variant<T, Reason> state_;
};

}  // namespace fa::render
