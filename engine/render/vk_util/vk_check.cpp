#include "vk_check.h"

namespace fa::render {

const char* vkResultName(VkResult result) {
    switch (result) {
#define FA_VK_RESULT(name) \
    case name:             \
        return #name;
        FA_VK_RESULT(VK_SUCCESS)
        FA_VK_RESULT(VK_NOT_READY)
        FA_VK_RESULT(VK_TIMEOUT)
        FA_VK_RESULT(VK_INCOMPLETE)
        FA_VK_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
        FA_VK_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        FA_VK_RESULT(VK_ERROR_INITIALIZATION_FAILED)
        FA_VK_RESULT(VK_ERROR_DEVICE_LOST)
        FA_VK_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
        FA_VK_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
        FA_VK_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
        FA_VK_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
        FA_VK_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
        FA_VK_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
        FA_VK_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
        FA_VK_RESULT(VK_ERROR_FRAGMENTED_POOL)
        FA_VK_RESULT(VK_ERROR_UNKNOWN)
        FA_VK_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
        FA_VK_RESULT(VK_ERROR_SURFACE_LOST_KHR)
        FA_VK_RESULT(VK_ERROR_OUT_OF_DATE_KHR)
        FA_VK_RESULT(VK_SUBOPTIMAL_KHR)
#undef FA_VK_RESULT
    default:
        return "VK_RESULT_UNKNOWN";
    }
}

void vkCheck(VkResult result, const char* origin) {
    if (result == VK_SUCCESS) return;
    std::string message = std::string("VkResult failure [") + vkResultName(result) + "] Origin: " + origin;
    // The one failure a user can meet on a working install: say what it means and what to do.
    if (result == VK_ERROR_DEVICE_LOST)
        message += ": the GPU was lost (its driver reset it after a fault or a hang, or it was removed); "
                   "nothing more can be drawn on it until the program starts again";
    throw GpuError(message);
}

}  // namespace fa::render
