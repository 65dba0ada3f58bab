// fd_vk_device and fd_vk_face: the Vulkan runtime on the caller's device, recording into
// the caller's command buffers and writing into the caller's buffers.
#include "handles.h"

using fd::c::fail;
using fd::c::guarded;

namespace {
fd::vk::GpuRigLimits limitsOf(uint32_t framesInFlight) {
    fd::vk::GpuRigLimits limits;
    if (framesInFlight > 0) limits.framesInFlight = framesInFlight;
    return limits;
}
}  // namespace

extern "C" {

fd_status fd_vk_device_create(const fd_vk_context* context, fd_vk_device** device) {
    if (!device) return fail(nullptr, FD_INVALID_ARGUMENT, "fd_vk_device_create: device is NULL");
    *device = nullptr;
    if (!context || !context->device || !context->physical_device || !context->get_instance_proc_addr)
        return fail(nullptr, FD_INVALID_ARGUMENT,
                    "fd_vk_device_create: the context needs the instance, the physical device, the device and vkGetInstanceProcAddr");
    return guarded(nullptr, [&] {
        fd::vk::DeviceContext ctx;
        ctx.instance = context->instance;
        ctx.physicalDevice = context->physical_device;
        ctx.device = context->device;
        ctx.queueFamily = context->queue_family;
        ctx.getInstanceProcAddr = context->get_instance_proc_addr;
        ctx.allocator = context->allocator;
        auto evaluator = fd::vk::DeviceEvaluator::create(ctx);
        if (!evaluator) return fail(nullptr, evaluator.error());
        *device = new fd_vk_device{std::shared_ptr<fd::vk::DeviceEvaluator>(std::move(*evaluator)), {}};
        return FD_OK;
    });
}

void fd_vk_device_free(fd_vk_device* device) { delete device; }
const char* fd_vk_device_error(const fd_vk_device* device) { return device ? device->error.c_str() : "fd_vk_device_error: device is NULL"; }

void fd_vk_device_mark_lost(fd_vk_device* device) {
    if (device) device->evaluator->markDeviceLost();
}

fd_status fd_vk_face_create(fd_vk_device* device, fd_rig* rig, uint32_t frames_in_flight, fd_vk_face** face) {
    if (!face) return fail(nullptr, FD_INVALID_ARGUMENT, "fd_vk_face_create: face is NULL");
    *face = nullptr;
    if (!device || !rig) return fail(nullptr, FD_INVALID_ARGUMENT, "fd_vk_face_create: device or rig is NULL");
    return guarded(nullptr, [&] {
        auto gpu = fd::vk::GpuRig::create(*device->evaluator, rig->rig->runtime.tables, limitsOf(frames_in_flight));
        if (!gpu) return fail(nullptr, gpu.error());
        *face = new fd_vk_face{device->evaluator, rig->rig, std::move(*gpu), {}};
        return FD_OK;
    });
}

fd_status fd_vk_face_create_sharing(fd_vk_face* first, uint32_t frames_in_flight, fd_vk_face** face) {
    if (!face) return fail(nullptr, FD_INVALID_ARGUMENT, "fd_vk_face_create_sharing: face is NULL");
    *face = nullptr;
    if (!first) return fail(nullptr, FD_INVALID_ARGUMENT, "fd_vk_face_create_sharing: first is NULL");
    return guarded(nullptr, [&] {
        auto gpu = fd::vk::GpuRig::createSharingTables(*first->gpu, limitsOf(frames_in_flight));
        if (!gpu) return fail(nullptr, gpu.error());
        *face = new fd_vk_face{first->evaluator, first->rig, std::move(*gpu), {}};
        return FD_OK;
    });
}

void fd_vk_face_free(fd_vk_face* face) { delete face; }
const char* fd_vk_face_error(const fd_vk_face* face) { return face ? face->error.c_str() : "fd_vk_face_error: face is NULL"; }

void fd_vk_face_record_upload(fd_vk_face* face, VkCommandBuffer cmd) {
    if (face && cmd) face->gpu->recordUpload(cmd);
}

void fd_vk_face_release_upload(fd_vk_face* face) {
    if (face) face->gpu->releaseUploadBuffers();
}

fd_status fd_vk_face_add_output(fd_vk_face* face, const fd_vk_output* output, uint32_t* id) {
    if (!face || !output || !id) return fail(face ? &face->error : nullptr, FD_INVALID_ARGUMENT, "fd_vk_face_add_output: face, output or id is NULL");
    return guarded(&face->error, [&] {
        fd::vk::OutputBinding binding;
        binding.buffer = output->buffer;
        binding.bufferSize = output->buffer_size;
        binding.offsetBytes = output->offset_bytes;
        binding.strideFloats = output->stride_floats;
        binding.positionOffsetFloats = output->position_offset_floats;
        binding.normalOffsetFloats = output->normal_offset_floats;
        if (output->consumer_stage) binding.consumerStage = output->consumer_stage;
        if (output->consumer_access) binding.consumerAccess = output->consumer_access;
        auto registered = face->gpu->registerOutput(binding);
        if (!registered) return fail(&face->error, registered.error());
        *id = *registered;
        return FD_OK;
    });
}

fd_status fd_vk_face_update(fd_vk_face* face, uint32_t slot, const fd_solver* solver) {
    if (!face || !solver) return fail(face ? &face->error : nullptr, FD_INVALID_ARGUMENT, "fd_vk_face_update: face or solver is NULL");
    if (!solver->solved) return fail(&face->error, FD_INVALID_ARGUMENT, "fd_vk_face_update: the solver has solved no frame yet (fd_solver_solve)");
    if (solver->rig != face->rig) return fail(&face->error, FD_INVALID_ARGUMENT, "fd_vk_face_update: the solver is of another rig than the face");
    if (slot >= face->gpu->framesInFlight())
        return fail(&face->error, FD_INVALID_ARGUMENT,
                    "fd_vk_face_update: slot " + std::to_string(slot) + " is not below the face's " + std::to_string(face->gpu->framesInFlight()) +
                        " frames in flight");
    return guarded(&face->error, [&] {
        if (auto updated = face->gpu->update(slot, solver->frame); !updated) return fail(&face->error, updated.error());
        return FD_OK;
    });
}

void fd_vk_face_record(fd_vk_face* face, VkCommandBuffer cmd, uint32_t slot, uint32_t output) {
    if (face && cmd && slot < face->gpu->framesInFlight() && output < face->gpu->outputCount()) face->gpu->record(cmd, slot, output);
}

}  // extern "C"
