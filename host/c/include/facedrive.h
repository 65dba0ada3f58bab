/* facedrive.h: facedrive's C interface (the shared library facedrive::c, libfacedrive.so).
 *
 * A face mesh animated from sparse motion-capture markers, for engines whose plugins speak
 * C (and C# through P/Invoke): load a rig, read its mesh and features, solve a frame of
 * feature positions and deform it into your buffer on the CPU, or record it on your Vulkan
 * device into your command buffer and vertex buffer.
 *
 *   fd_rig* rig;
 *   if (fd_rig_load("face.fdrig", &rig) != FD_OK) { puts(fd_last_error()); return 1; }
 *   fd_solver* solver;
 *   fd_solver_create(rig, NULL, -1.0, &solver);                // the rig's default method
 *   fd_solver_solve(solver, features, 3 * fd_rig_feature_count(rig));
 *   fd_solver_deform(solver, positions, normals, 3 * fd_rig_vertex_count(rig));
 *
 * Conventions:
 * - Handles are opaque; every fd_*_free accepts NULL. A solver or a Vulkan face keeps what
 *   it was made from alive, so handles may be freed in any order.
 * - A function that can fail returns fd_status. The message of a call on a handle is that
 *   handle's (fd_rig_error, fd_solver_error, ...) until its next failing call; a call that
 *   makes a handle, or fails before it has one, leaves its message in fd_last_error()
 *   (per thread). Messages name the source, the place and the problem, and are printable.
 * - No C++ type or exception crosses this interface.
 * - A handle is used by one thread at a time; different handles on different threads.
 * - Arrays are packed row-major: 3 floats (or doubles) per vertex or feature; `count`
 *   arguments are the array's length in elements, checked against what the call writes.
 * - Units and order are the rig's: features in fd_rig_feature_name order, in the rig's
 *   units (as its rest positions); a feature whose three values are NaN is missing that
 *   frame (left out of the solve, not an error); an infinite value is an error.
 */
#ifndef FACEDRIVE_H
#define FACEDRIVE_H

#include <stddef.h>
#include <stdint.h>

#include <vulkan/vulkan.h> /* handle and struct types; works with VK_NO_PROTOTYPES */
#include <facedrive/version.h>

#if defined(FD_BUILDING_C_API)
#define FD_API __attribute__((visibility("default")))
#else
#define FD_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* FACEDRIVE_VERSION_MAJOR/MINOR/PATCH (facedrive/version.h): the headers'. */
#define FD_MAKE_VERSION(major, minor, patch) (((uint32_t)(major) << 22) | ((uint32_t)(minor) << 12) | (uint32_t)(patch))
#define FD_HEADER_VERSION FD_MAKE_VERSION(FACEDRIVE_VERSION_MAJOR, FACEDRIVE_VERSION_MINOR, FACEDRIVE_VERSION_PATCH)

/* The library's version, FD_MAKE_VERSION packed: compare its major and minor with the headers'. */
FD_API uint32_t fd_version(void);
FD_API const char* fd_version_string(void);

typedef enum fd_status {
    FD_OK = 0,
    FD_INVALID_ARGUMENT = 1, /* a null pointer, an index or a count out of range, an unknown method */
    FD_INVALID_INPUT = 2,    /* malformed or inconsistent data: a file, a frame's features */
    FD_IO_ERROR = 3,         /* a file could not be opened or read */
    FD_SINGULAR = 4,         /* a linear system cannot be solved (coincident features) */
    FD_UNSUPPORTED = 5,      /* valid input this build does not handle (a method the rig has no tables for) */
    FD_DEVICE_ERROR = 6,     /* a Vulkan call failed (fd_vk_device_error says which and its VkResult) */
    FD_OUT_OF_MEMORY = 7,
    FD_INTERNAL_ERROR = 8
} fd_status;

/* This thread's message of the last call that failed before it had a handle (a load, a create). */
FD_API const char* fd_last_error(void);

/* ---- Rigs ---------------------------------------------------------------------------- */

typedef struct fd_rig fd_rig;

/* A baked rig (.fdrig, loaded as it is) or a rig file (JSON: its precompute runs now). */
FD_API fd_status fd_rig_load(const char* path, fd_rig** rig);
FD_API void fd_rig_free(fd_rig* rig);
FD_API const char* fd_rig_error(const fd_rig* rig);

FD_API uint32_t fd_rig_vertex_count(const fd_rig* rig);
FD_API uint32_t fd_rig_triangle_count(const fd_rig* rig);
/* The rest mesh: 3 * vertex_count floats; 3 * triangle_count 0-based indices. */
FD_API fd_status fd_rig_rest_positions(fd_rig* rig, float* positions, size_t count);
FD_API fd_status fd_rig_triangles(fd_rig* rig, uint32_t* indices, size_t count);

FD_API uint32_t fd_rig_feature_count(const fd_rig* rig);
/* A feature's name (NULL out of range; valid while the rig lives) and its vertex (-1 out of range). */
FD_API const char* fd_rig_feature_name(const fd_rig* rig, uint32_t feature);
FD_API int32_t fd_rig_feature_vertex(const fd_rig* rig, uint32_t feature);
/* The features' rest positions, 3 * feature_count doubles: a frame's targets are these plus its motion. */
FD_API fd_status fd_rig_feature_rest(fd_rig* rig, double* positions, size_t count);

/* The blendshapes (the face's own expressions; 0 without a basis) and their names. */
FD_API uint32_t fd_rig_shape_count(const fd_rig* rig);
FD_API const char* fd_rig_shape_name(const fd_rig* rig, uint32_t shape);

/* Method names: "biharmonic", "hybrid", "pbw", "rbf", "grbf", "blendshapes", "blendshapes-only". */
FD_API const char* fd_rig_default_method(const fd_rig* rig);
FD_API int fd_rig_supports(const fd_rig* rig, const char* method);

/* ---- Solving a frame and deforming on the CPU ------------------------------------------ */

typedef struct fd_solver fd_solver;

/* A take's frame-by-frame solve on `rig`: `method` NULL is the rig's default; `alpha`
 * hybrid's blend (1 pure PBW, 0 pure RBF), below 0 for the rig file's (else 0.5). A
 * blendshape method's weights are warm-started from the previous frame (fd_solver_reset
 * after a cut). */
FD_API fd_status fd_solver_create(fd_rig* rig, const char* method, double alpha, fd_solver** solver);
FD_API void fd_solver_free(fd_solver* solver);
FD_API const char* fd_solver_error(const fd_solver* solver);
FD_API const char* fd_solver_method(const fd_solver* solver);

/* Solves one frame: `features` 3 * feature_count doubles, target positions in the rig's units. */
FD_API fd_status fd_solver_solve(fd_solver* solver, const double* features, size_t count);
/* The last frame's blendshape weights, shape_count floats in [0, 1] (a blendshape method). */
FD_API fd_status fd_solver_weights(fd_solver* solver, float* weights, size_t count);
/* The last frame deformed on the CPU: 3 * vertex_count floats of positions, and of unit
 * normals when `normals` is not NULL. Equal, bit for bit, to the Vulkan evaluator's. */
FD_API fd_status fd_solver_deform(fd_solver* solver, float* positions, float* normals, size_t count);
/* Forgets the previous frame (a cut in the take). */
FD_API void fd_solver_reset(fd_solver* solver);

/* ---- Deforming on your Vulkan device ----------------------------------------------------- */

/* The handles your renderer lends: facedrive never creates or destroys any of them. */
typedef struct fd_vk_context {
    VkInstance instance;
    VkPhysicalDevice physical_device;
    VkDevice device;
    uint32_t queue_family; /* the family whose queues run facedrive's commands */
    PFN_vkGetInstanceProcAddr get_instance_proc_addr;
    const VkAllocationCallbacks* allocator; /* NULL: the driver's */
} fd_vk_context;

typedef struct fd_vk_device fd_vk_device;
typedef struct fd_vk_face fd_vk_face;

/* facedrive's layouts and pipelines on your device, compiled once. */
FD_API fd_status fd_vk_device_create(const fd_vk_context* context, fd_vk_device** device);
FD_API void fd_vk_device_free(fd_vk_device* device);
FD_API const char* fd_vk_device_error(const fd_vk_device* device);
/* Your word that the device is lost: its faces refuse work from then on (freeing stays valid). */
FD_API void fd_vk_device_mark_lost(fd_vk_device* device);

/* Where a face's vertices go in a buffer you own (STORAGE_BUFFER usage, and VERTEX_BUFFER to draw it). */
typedef struct fd_vk_output {
    VkBuffer buffer;
    VkDeviceSize buffer_size;
    VkDeviceSize offset_bytes; /* vertex 0's first byte, a multiple of 4 */
    uint32_t stride_floats;    /* floats per interleaved vertex (3: positions alone) */
    uint32_t position_offset_floats;
    int32_t normal_offset_floats;        /* -1: no normals */
    VkPipelineStageFlags consumer_stage; /* who reads it after fd_vk_face_record (0: vertex input) */
    VkAccessFlags consumer_access;       /* (0: vertex attribute read) */
} fd_vk_output;

/* A rig's tables on the device with a ring of `frames_in_flight` parameter slots (0: 2). */
FD_API fd_status fd_vk_face_create(fd_vk_device* device, fd_rig* rig, uint32_t frames_in_flight, fd_vk_face** face);
/* Another face of `first`'s rig (a crowd of one head): it shares first's tables on the
 * device (uploaded by first's record_upload; its own records nothing), with its own ring,
 * outputs and pose. Creating it copies nothing to the device. */
FD_API fd_status fd_vk_face_create_sharing(fd_vk_face* first, uint32_t frames_in_flight, fd_vk_face** face);
FD_API void fd_vk_face_free(fd_vk_face* face);
FD_API const char* fd_vk_face_error(const fd_vk_face* face);
/* Records the one-time upload of the rig's tables; submit it before the first record. */
FD_API void fd_vk_face_record_upload(fd_vk_face* face, VkCommandBuffer cmd);
/* Frees the upload's staging memory once that submission has completed. */
FD_API void fd_vk_face_release_upload(fd_vk_face* face);
FD_API fd_status fd_vk_face_add_output(fd_vk_face* face, const fd_vk_output* output, uint32_t* id);
/* The solver's last frame into ring slot `slot` (the GPU must not be reading that slot). */
FD_API fd_status fd_vk_face_update(fd_vk_face* face, uint32_t slot, const fd_solver* solver);
/* Records into `cmd`: a barrier from the output's consumer, the deform (and normals)
 * dispatches, a barrier to the consumer. No allocation, submission or wait. */
FD_API void fd_vk_face_record(fd_vk_face* face, VkCommandBuffer cmd, uint32_t slot, uint32_t output);

#ifdef __cplusplus
}
#endif

#endif /* FACEDRIVE_H */
