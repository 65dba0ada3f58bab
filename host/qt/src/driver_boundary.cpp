#include "driver_boundary.h"

#include <volk.h>

#include <cstring>

#include "allocation_count.h"

namespace fd::qt {
namespace {

/// One entry point's wrapper: the driver's function, called with counting paused.
template <class Pfn, int Id>
struct Paused;
template <class R, class... A, int Id>
struct Paused<R(VKAPI_PTR*)(A...), Id> {
    static inline R(VKAPI_PTR* real)(A...) = nullptr;
    static R VKAPI_CALL call(A... args) {
        PauseCounting pause;
        return real(args...);
    }
};

struct Entry {
    const char* name;
    PFN_vkVoidFunction (*wrap)(PFN_vkVoidFunction real);
};

template <class Pfn, int Id>
PFN_vkVoidFunction wrap(PFN_vkVoidFunction real) {
    if (!real) return nullptr;
    Paused<Pfn, Id>::real = reinterpret_cast<Pfn>(real);
    return reinterpret_cast<PFN_vkVoidFunction>(&Paused<Pfn, Id>::call);
}

#define FD_ENTRY(n, name) \
    { #name, &wrap < PFN_##name, n> }
const Entry kRecording[] = {
    FD_ENTRY(0, vkCmdBindDescriptorSets), FD_ENTRY(1, vkCmdBindPipeline),    FD_ENTRY(2, vkCmdCopyBuffer),   FD_ENTRY(3, vkCmdDispatch),
    FD_ENTRY(4, vkCmdPipelineBarrier),    FD_ENTRY(5, vkCmdPushConstants),   FD_ENTRY(6, vkCmdSetViewport),  FD_ENTRY(7, vkCmdSetScissor),
    FD_ENTRY(8, vkCmdBindVertexBuffers),  FD_ENTRY(9, vkCmdBindIndexBuffer), FD_ENTRY(10, vkCmdDrawIndexed), FD_ENTRY(11, vkCmdClearAttachments),
};
#undef FD_ENTRY

PFN_vkVoidFunction wrapped(const char* name, PFN_vkVoidFunction real) {
    for (const Entry& e : kRecording)
        if (std::strcmp(name, e.name) == 0) return e.wrap(real);
    return real;
}

PFN_vkGetInstanceProcAddr realGetInstanceProcAddr = nullptr;
PFN_vkGetDeviceProcAddr realGetDeviceProcAddr = nullptr;

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL boundaryGetDeviceProcAddr(VkDevice device, const char* name) {
    return wrapped(name, realGetDeviceProcAddr(device, name));
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL boundaryGetInstanceProc(VkInstance instance, const char* name) {
    if (std::strcmp(name, "vkGetDeviceProcAddr") == 0) {
        realGetDeviceProcAddr = reinterpret_cast<PFN_vkGetDeviceProcAddr>(realGetInstanceProcAddr(instance, name));
        return reinterpret_cast<PFN_vkVoidFunction>(&boundaryGetDeviceProcAddr);
    }
    return wrapped(name, realGetInstanceProcAddr(instance, name));
}

}  // namespace

PFN_vkGetInstanceProcAddr boundaryGetInstanceProcAddr(PFN_vkGetInstanceProcAddr real) {
    realGetInstanceProcAddr = real;
    return &boundaryGetInstanceProc;
}

void wrapVolkRecordingCalls() {
#define FD_WRAP_VOLK(name) name = reinterpret_cast<PFN_##name>(wrapped(#name, reinterpret_cast<PFN_vkVoidFunction>(name)));
    FD_WRAP_VOLK(vkCmdBindPipeline)
    FD_WRAP_VOLK(vkCmdSetViewport)
    FD_WRAP_VOLK(vkCmdSetScissor)
    FD_WRAP_VOLK(vkCmdBindVertexBuffers)
    FD_WRAP_VOLK(vkCmdBindIndexBuffer)
    FD_WRAP_VOLK(vkCmdPushConstants)
    FD_WRAP_VOLK(vkCmdDrawIndexed)
    FD_WRAP_VOLK(vkCmdClearAttachments)
#undef FD_WRAP_VOLK
}

}  // namespace fd::qt
