/* The C interface from C11, on a baked rig (argv[1]): the rig's queries, a frame solved and
 * deformed on the CPU against analytic answers (no motion is the rest mesh; a feature's
 * vertex follows it), bad calls answered with statuses and messages, and the same frame
 * recorded on a Vulkan device this program makes (validation layer on, any message a
 * failure) into its own buffer, equal to the CPU's bit for bit. */
#include <facedrive.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures = 0;
#define CHECK(cond, ...)                                               \
    do {                                                               \
        if (!(cond)) {                                                 \
            fprintf(stderr, "%s:%d: %s: ", __FILE__, __LINE__, #cond); \
            fprintf(stderr, __VA_ARGS__);                              \
            fprintf(stderr, "\n");                                     \
            ++failures;                                                \
        }                                                              \
    } while (0)
#define VK_CHECK(call)                                                                  \
    do {                                                                                \
        VkResult r_ = (call);                                                           \
        if (r_ != VK_SUCCESS) {                                                         \
            fprintf(stderr, "%s:%d: %s: VkResult %d\n", __FILE__, __LINE__, #call, r_); \
            return 1;                                                                   \
        }                                                                               \
    } while (0)

static int validationMessages = 0;
static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT type,
                                                const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    (void)severity, (void)type, (void)user;
    fprintf(stderr, "validation: %s\n", data->pMessage);
    ++validationMessages;
    return VK_FALSE;
}

static int cpuChecks(fd_rig* rig, uint32_t vertices, uint32_t features, float* cpuPositions, float* cpuNormals, fd_solver** solverOut) {
    float* rest = malloc(sizeof(float) * 3 * vertices);
    double* targets = malloc(sizeof(double) * 3 * features);
    CHECK(fd_rig_rest_positions(rig, rest, 3 * vertices) == FD_OK, "%s", fd_rig_error(rig));
    CHECK(fd_rig_feature_rest(rig, targets, 3 * features) == FD_OK, "%s", fd_rig_error(rig));
    for (uint32_t i = 0; i < features; ++i) {
        const int32_t v = fd_rig_feature_vertex(rig, i);
        CHECK(v >= 0 && (uint32_t)v < vertices && fd_rig_feature_name(rig, i) != NULL, "feature %u", i);
        for (int k = 0; k < 3; ++k) CHECK(fabs(targets[3 * i + k] - rest[3 * v + k]) < 1e-4, "feature %u's rest is its vertex's", i);
    }
    CHECK(fd_rig_feature_name(rig, features) == NULL && fd_rig_feature_vertex(rig, features) == -1, "out of range");
    CHECK(fd_rig_rest_positions(rig, rest, 3) == FD_INVALID_ARGUMENT && strstr(fd_rig_error(rig), "count is 3") != NULL, "%s", fd_rig_error(rig));

    fd_solver* solver = NULL;
    CHECK(fd_solver_create(rig, "nonsense", -1.0, &solver) == FD_INVALID_ARGUMENT && solver == NULL, "an unknown method");
    CHECK(strstr(fd_last_error(), "'nonsense' is not a method") != NULL, "%s", fd_last_error());
    CHECK(fd_solver_create(rig, "hybrid", -1.0, &solver) == FD_OK, "%s", fd_last_error());
    CHECK(strcmp(fd_solver_method(solver), "hybrid") == 0, "%s", fd_solver_method(solver));
    CHECK(fd_solver_deform(solver, cpuPositions, NULL, 3 * vertices) == FD_INVALID_ARGUMENT, "deform before a solve");

    /* No motion: the rest mesh. */
    CHECK(fd_solver_solve(solver, targets, 3 * features) == FD_OK, "%s", fd_solver_error(solver));
    CHECK(fd_solver_deform(solver, cpuPositions, NULL, 3 * vertices) == FD_OK, "%s", fd_solver_error(solver));
    double worst = 0;
    for (uint32_t j = 0; j < 3 * vertices; ++j) worst = fmax(worst, fabs(cpuPositions[j] - rest[j]));
    CHECK(worst < 1e-5, "no motion moved a vertex by %g", worst);

    /* Feature 0 up by 0.5 and feature 1 missing: feature 0's vertex goes with it. */
    targets[1] += 0.5;
    for (int k = 0; k < 3; ++k) targets[3 + k] = NAN;
    CHECK(fd_solver_solve(solver, targets, 3 * features) == FD_OK, "a missing feature is data: %s", fd_solver_error(solver));
    CHECK(fd_solver_deform(solver, cpuPositions, cpuNormals, 3 * vertices) == FD_OK, "%s", fd_solver_error(solver));
    const int32_t v0 = fd_rig_feature_vertex(rig, 0);
    CHECK(fabs(cpuPositions[3 * v0 + 1] - (rest[3 * v0 + 1] + 0.5)) < 1e-3, "feature 0's vertex at %g, its target %g", cpuPositions[3 * v0 + 1],
          rest[3 * v0 + 1] + 0.5);
    for (uint32_t j = 0; j < vertices; ++j) {
        const float* n = cpuNormals + 3 * j;
        CHECK(fabs(n[0] * n[0] + n[1] * n[1] + n[2] * n[2] - 1.0) < 1e-4, "normal %u is not unit", j);
    }

    /* Bad frames: a wrong count, an infinite value. */
    CHECK(fd_solver_solve(solver, targets, 3) == FD_INVALID_ARGUMENT && strstr(fd_solver_error(solver), "fd_solver_solve") != NULL, "%s",
          fd_solver_error(solver));
    double saved = targets[0];
    targets[0] = INFINITY;
    CHECK(fd_solver_solve(solver, targets, 3 * features) == FD_INVALID_INPUT && strlen(fd_solver_error(solver)) > 0, "an infinite value: %s",
          fd_solver_error(solver));
    targets[0] = saved;
    CHECK(fd_solver_solve(solver, targets, 3 * features) == FD_OK, "%s", fd_solver_error(solver));
    float weight;
    CHECK(fd_solver_weights(solver, &weight, 1) == FD_INVALID_ARGUMENT, "hybrid has no weights");
    free(rest);
    free(targets);
    *solverOut = solver;
    return 0;
}

static uint32_t memoryType(VkPhysicalDevice gpu, uint32_t bits, VkMemoryPropertyFlags want) {
    VkPhysicalDeviceMemoryProperties p;
    vkGetPhysicalDeviceMemoryProperties(gpu, &p);
    for (uint32_t i = 0; i < p.memoryTypeCount; ++i)
        if ((bits & (1u << i)) && (p.memoryTypes[i].propertyFlags & want) == want) return i;
    return UINT32_MAX;
}

/* The frame on a device of this program's, recorded through the C interface into its buffer. */
static int vulkanChecks(fd_rig* rig, fd_solver* solver, uint32_t vertices, const float* cpuPositions, const float* cpuNormals) {
    const char* layer = "VK_LAYER_KHRONOS_validation";
    const char* extension = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
    VkApplicationInfo app = {VK_STRUCTURE_TYPE_APPLICATION_INFO, NULL, "facedrive_c_consumer", 1, NULL, 0, VK_API_VERSION_1_2};
    VkInstanceCreateInfo ici = {VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO, NULL, 0, &app, 1, &layer, 1, &extension};
    VkInstance instance;
    VK_CHECK(vkCreateInstance(&ici, NULL, &instance));
    PFN_vkCreateDebugUtilsMessengerEXT createMessenger = (PFN_vkCreateDebugUtilsMessengerEXT)vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT");
    PFN_vkDestroyDebugUtilsMessengerEXT destroyMessenger =
        (PFN_vkDestroyDebugUtilsMessengerEXT)vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT");
    VkDebugUtilsMessengerCreateInfoEXT mci = {
        VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
        NULL,
        0,
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
        VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT,
        onMessage,
        NULL};
    VkDebugUtilsMessengerEXT messenger;
    VK_CHECK(createMessenger(instance, &mci, NULL, &messenger));
    uint32_t count = 1;
    VkPhysicalDevice gpu;
    VkResult listed = vkEnumeratePhysicalDevices(instance, &count, &gpu);
    if ((listed != VK_SUCCESS && listed != VK_INCOMPLETE) || count == 0) {
        fprintf(stderr, "no Vulkan device\n");
        return 1;
    }
    uint32_t families = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(gpu, &families, NULL);
    VkQueueFamilyProperties props[16];
    families = families > 16 ? 16 : families;
    vkGetPhysicalDeviceQueueFamilyProperties(gpu, &families, props);
    uint32_t family = 0;
    while (family < families && !(props[family].queueFlags & VK_QUEUE_COMPUTE_BIT)) ++family;
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo qci = {VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO, NULL, 0, family, 1, &priority};
    VkDeviceCreateInfo dci = {VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, NULL, 0, 1, &qci, 0, NULL, 0, NULL, NULL};
    VkDevice device;
    VK_CHECK(vkCreateDevice(gpu, &dci, NULL, &device));
    VkQueue queue;
    vkGetDeviceQueue(device, family, 0, &queue);

    fd_vk_context context = {instance, gpu, device, family, vkGetInstanceProcAddr, NULL};
    fd_vk_device* fdDevice = NULL;
    fd_vk_face* face = NULL;
    CHECK(fd_vk_device_create(&context, &fdDevice) == FD_OK, "%s", fd_last_error());
    CHECK(fd_vk_face_create(fdDevice, rig, 2, &face) == FD_OK, "%s", fd_last_error());
    if (!face) return 1;

    /* A second face sharing the first one's tables, writing the second half of the buffer. */
    fd_vk_face* twin = NULL;
    CHECK(fd_vk_face_create_sharing(face, 2, &twin) == FD_OK, "%s", fd_last_error());
    if (!twin) return 1;

    /* Interleaved position and normal, host-visible so that this program reads it back. */
    const VkDeviceSize size = sizeof(float) * 12 * vertices;
    VkBufferCreateInfo bci = {VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                              NULL,
                              0,
                              size,
                              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                              VK_SHARING_MODE_EXCLUSIVE,
                              0,
                              NULL};
    VkBuffer buffer;
    VK_CHECK(vkCreateBuffer(device, &bci, NULL, &buffer));
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device, buffer, &req);
    VkMemoryAllocateInfo mai = {VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, NULL, req.size,
                                memoryType(gpu, req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT)};
    VkDeviceMemory memory;
    VK_CHECK(vkAllocateMemory(device, &mai, NULL, &memory));
    VK_CHECK(vkBindBufferMemory(device, buffer, memory, 0));
    fd_vk_output output = {buffer, size, 0, 6, 0, 3, VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT};
    uint32_t id = 0;
    CHECK(fd_vk_face_add_output(face, &output, &id) == FD_OK, "%s", fd_vk_face_error(face));
    output.offset_bytes = 2;
    uint32_t unused;
    CHECK(fd_vk_face_add_output(face, &output, &unused) != FD_OK && strlen(fd_vk_face_error(face)) > 0, "an offset not a multiple of 4");
    CHECK(fd_vk_face_update(face, 2, solver) == FD_INVALID_ARGUMENT, "slot 2 of 2");
    CHECK(fd_vk_face_update(face, 0, solver) == FD_OK, "%s", fd_vk_face_error(face));
    fd_vk_output twinOutput = {buffer, size, sizeof(float) * 6 * vertices, 6, 0, 3, VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT};
    uint32_t twinId = 0;
    CHECK(fd_vk_face_add_output(twin, &twinOutput, &twinId) == FD_OK, "%s", fd_vk_face_error(twin));
    CHECK(fd_vk_face_update(twin, 1, solver) == FD_OK, "%s", fd_vk_face_error(twin));

    VkCommandPoolCreateInfo pci = {VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO, NULL, 0, family};
    VkCommandPool pool;
    VK_CHECK(vkCreateCommandPool(device, &pci, NULL, &pool));
    VkCommandBufferAllocateInfo cai = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO, NULL, pool, VK_COMMAND_BUFFER_LEVEL_PRIMARY, 1};
    VkCommandBuffer cmd;
    VK_CHECK(vkAllocateCommandBuffers(device, &cai, &cmd));
    VkCommandBufferBeginInfo begin = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO, NULL, VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT, NULL};
    VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    fd_vk_face_record_upload(face, cmd);
    fd_vk_face_record_upload(twin, cmd); /* records nothing: its tables are the first face's */
    fd_vk_face_record(face, cmd, 0, id);
    fd_vk_face_record(twin, cmd, 1, twinId);
    VK_CHECK(vkEndCommandBuffer(cmd));
    VkSubmitInfo submit = {VK_STRUCTURE_TYPE_SUBMIT_INFO, NULL, 0, NULL, NULL, 1, &cmd, 0, NULL};
    VK_CHECK(vkQueueSubmit(queue, 1, &submit, VK_NULL_HANDLE));
    VK_CHECK(vkQueueWaitIdle(queue));
    fd_vk_face_release_upload(face);
    fd_vk_face_release_upload(twin);

    float* mapped;
    VK_CHECK(vkMapMemory(device, memory, 0, size, 0, (void**)&mapped));
    /* Positions bit for bit (lavapipe's arithmetic is IEEE's, as the CPU's); normals to float rounding. */
    int differ = 0;
    double normalError = 0;
    for (uint32_t j = 0; j < 2 * vertices; ++j) { /* the first face's vertices, then its twin's */
        const uint32_t v = j % vertices;
        differ += memcmp(mapped + 6 * j, cpuPositions + 3 * v, 12) != 0;
        for (int k = 0; k < 3; ++k) normalError = fmax(normalError, fabs(mapped[6 * j + 3 + k] - cpuNormals[3 * v + k]));
    }
    CHECK(differ == 0, "%d of %u vertices' positions differ between Vulkan and the CPU", differ, 2 * vertices);
    CHECK(normalError < 1e-5, "normals differ by %g between Vulkan and the CPU", normalError);
    vkUnmapMemory(device, memory);

    fd_vk_device_free(fdDevice); /* before its faces: they keep it alive */
    fd_vk_face_free(face);       /* before its twin: the tables live on with it */
    fd_vk_face_free(twin);
    vkDestroyCommandPool(device, pool, NULL);
    vkDestroyBuffer(device, buffer, NULL);
    vkFreeMemory(device, memory, NULL);
    vkDestroyDevice(device, NULL);
    destroyMessenger(instance, messenger, NULL);
    vkDestroyInstance(instance, NULL);
    CHECK(validationMessages == 0, "%d validation message(s)", validationMessages);
    return 0;
}

int main(int argc, char** argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: facedrive_c_consumer FACE.fdrig\n");
        return 2;
    }
    CHECK(fd_version() == FD_HEADER_VERSION, "library %s, headers %s", fd_version_string(), FACEDRIVE_VERSION_STRING);
    fd_rig* rig = NULL;
    CHECK(fd_rig_load("/nonexistent/face.fdrig", &rig) == FD_IO_ERROR && rig == NULL, "a missing file");
    CHECK(strstr(fd_last_error(), "/nonexistent/face.fdrig") != NULL, "the message names the file: %s", fd_last_error());
    CHECK(fd_rig_load(NULL, &rig) == FD_INVALID_ARGUMENT, "a NULL path");
    if (fd_rig_load(argv[1], &rig) != FD_OK) {
        fprintf(stderr, "%s\n", fd_last_error());
        return 1;
    }
    const uint32_t vertices = fd_rig_vertex_count(rig), features = fd_rig_feature_count(rig);
    CHECK(vertices > 0 && fd_rig_triangle_count(rig) > 0 && features > 0, "counts");
    uint32_t* triangles = malloc(sizeof(uint32_t) * 3 * fd_rig_triangle_count(rig));
    CHECK(fd_rig_triangles(rig, triangles, 3 * fd_rig_triangle_count(rig)) == FD_OK, "%s", fd_rig_error(rig));
    for (uint32_t t = 0; t < 3 * fd_rig_triangle_count(rig); ++t) CHECK(triangles[t] < vertices, "index %u", t);
    free(triangles);
    CHECK(fd_rig_supports(rig, fd_rig_default_method(rig)) && !fd_rig_supports(rig, "nonsense"), "methods");

    float* positions = malloc(sizeof(float) * 3 * vertices);
    float* normals = malloc(sizeof(float) * 3 * vertices);
    fd_solver* solver = NULL;
    int bad = cpuChecks(rig, vertices, features, positions, normals, &solver);
    if (!bad) bad = vulkanChecks(rig, solver, vertices, positions, normals);
    fd_rig_free(rig); /* before the solver: it keeps what it needs alive */
    if (solver) CHECK(fd_solver_deform(solver, positions, NULL, 3 * vertices) == FD_OK, "after the rig's free: %s", fd_solver_error(solver));
    fd_solver_free(solver);
    free(positions);
    free(normals);
    if (bad || failures) fprintf(stderr, "%d check(s) failed\n", failures + bad);
    else printf("facedrive C interface: %u vertices, %u features, CPU and Vulkan equal\n", vertices, features);
    return bad || failures ? 1 : 0;
}
