// fd_solver: a take's frame-by-frame solve on a rig, and the CPU evaluator that deforms it.
#include <algorithm>

#include "handles.h"

using fd::c::checkCount;
using fd::c::fail;
using fd::c::guarded;

extern "C" {

fd_status fd_solver_create(fd_rig* rig, const char* method, double alpha, fd_solver** solver) {
    if (!solver) return fail(nullptr, FD_INVALID_ARGUMENT, "fd_solver_create: solver is NULL");
    *solver = nullptr;
    if (!rig) return fail(nullptr, FD_INVALID_ARGUMENT, "fd_solver_create: rig is NULL");
    return guarded(nullptr, [&] {
        const fd::RigRuntime& runtime = rig->rig->runtime;
        fd::FrameSolveOptions options;
        options.method = runtime.defaultMethod();
        if (method) {
            const auto parsed = fd::parseMethod(method);
            if (!parsed) {
                std::string names;
                for (fd::DeformationMethod m : fd::kAllMethods) names += std::string(names.empty() ? "" : ", ") + fd::methodName(m);
                return fail(nullptr, FD_INVALID_ARGUMENT, std::string("fd_solver_create: '") + method + "' is not a method (" + names + ")");
            }
            options.method = *parsed;
        }
        if (!runtime.supports(options.method))  // a blendshape method on a rig without shapes among them
            return fail(nullptr, FD_UNSUPPORTED, std::string("fd_solver_create: the rig has no tables for ") + fd::methodName(options.method));
        if (!(alpha <= 1.0)) return fail(nullptr, FD_INVALID_ARGUMENT, "fd_solver_create: alpha must be at most 1 (below 0: the rig's, else 0.5)");
        options.alpha = alpha < 0 ? rig->rig->file.alpha.value_or(0.5) : alpha;
        *solver = new fd_solver{rig->rig, fd::FrameSolver(runtime, options), fd::CpuEvaluator(runtime.tables), {}, false, {}};
        return FD_OK;
    });
}

void fd_solver_free(fd_solver* solver) { delete solver; }
const char* fd_solver_error(const fd_solver* solver) { return solver ? solver->error.c_str() : "fd_solver_error: solver is NULL"; }
const char* fd_solver_method(const fd_solver* solver) { return solver ? fd::methodName(solver->solver.options().method) : nullptr; }

fd_status fd_solver_solve(fd_solver* solver, const double* features, size_t count) {
    if (!solver || !features) return fail(solver ? &solver->error : nullptr, FD_INVALID_ARGUMENT, "fd_solver_solve: solver or features is NULL");
    return guarded(&solver->error, [&] {
        const int n = solver->rig->runtime.featureCount();
        if (fd_status s = checkCount(&solver->error, "fd_solver_solve", count, 3 * static_cast<size_t>(n)); s != FD_OK) return s;
        Eigen::MatrixX3d positions(n, 3);
        for (int i = 0; i < n; ++i)
            for (int k = 0; k < 3; ++k) positions(i, k) = features[3 * i + k];
        solver->solved = false;
        if (auto solved = solver->solver.solve(positions, solver->frame); !solved) return fail(&solver->error, solved.error());
        solver->solved = true;
        return FD_OK;
    });
}

fd_status fd_solver_weights(fd_solver* solver, float* weights, size_t count) {
    if (!solver || !weights) return fail(solver ? &solver->error : nullptr, FD_INVALID_ARGUMENT, "fd_solver_weights: solver or weights is NULL");
    if (!solver->solved) return fail(&solver->error, FD_INVALID_ARGUMENT, "fd_solver_weights: no frame solved yet (fd_solver_solve)");
    if (!fd::usesBlendshapes(solver->frame.method))
        return fail(&solver->error, FD_INVALID_ARGUMENT,
                    std::string("fd_solver_weights: ") + fd::methodName(solver->frame.method) + " solves no blendshape weights");
    if (fd_status s = checkCount(&solver->error, "fd_solver_weights", count, solver->frame.weights.size()); s != FD_OK) return s;
    std::copy(solver->frame.weights.begin(), solver->frame.weights.end(), weights);
    return FD_OK;
}

fd_status fd_solver_deform(fd_solver* solver, float* positions, float* normals, size_t count) {
    if (!solver || !positions) return fail(solver ? &solver->error : nullptr, FD_INVALID_ARGUMENT, "fd_solver_deform: solver or positions is NULL");
    if (!solver->solved) return fail(&solver->error, FD_INVALID_ARGUMENT, "fd_solver_deform: no frame solved yet (fd_solver_solve)");
    return guarded(&solver->error, [&] {
        const size_t vertices = static_cast<size_t>(solver->rig->runtime.mesh.vertexCount());
        if (fd_status s = checkCount(&solver->error, "fd_solver_deform", count, 3 * vertices); s != FD_OK) return s;
        if (auto done = solver->evaluator.evaluate(solver->frame, positions, normals); !done) return fail(&solver->error, done.error());
        return FD_OK;
    });
}

void fd_solver_reset(fd_solver* solver) {
    if (solver) solver->solver.reset();
}

}  // extern "C"
