# Checks that the headers an embedder of baked rigs includes pull in none of the
# precompute: no Eigen sparse or Cholesky module, no geodesic solver, no precompute stage
# (run by ctest: cmake -DCXX=<compiler> -DINCLUDES=<dirs> -DOUT=<dir> -P check_runtime_headers.cmake).
# The compiler lists every header the translation unit reads (-M).
set(runtime_headers facedrive/io/baked_rig.h facedrive/deform/rig_runtime.h facedrive/deform/frame_params.h
                    facedrive/deform/cpu_evaluator.h facedrive/vulkan/gpu_rig.h)
set(forbidden Eigen/src/SparseCore Eigen/src/SparseCholesky Eigen/src/Cholesky Eigen/src/OrderingMethods Eigen/src/SparseLU
              Eigen/src/IterativeLinearSolvers facedrive/geodesics/ facedrive/deform/rig.h facedrive/deform/rbf_system.h
              facedrive/deform/pbw_weights.h facedrive/deform/biharmonic_weights.h facedrive/numerics/sparse_cholesky.h
              facedrive/mesh/cotan_operators.h)
set(unit "")
foreach(header ${runtime_headers})
  string(APPEND unit "#include <${header}>\n")
endforeach()
file(WRITE ${OUT}/runtime_headers.cpp "${unit}")
set(flags -std=c++20 -M)
foreach(dir ${INCLUDES})
  list(APPEND flags -I${dir})
endforeach()
execute_process(COMMAND ${CXX} ${flags} ${OUT}/runtime_headers.cpp RESULT_VARIABLE status OUTPUT_VARIABLE deps ERROR_VARIABLE errors)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "runtime headers: could not list the headers they read:\n${errors}")
endif()
set(found "")
foreach(pattern ${forbidden})
  string(FIND "${deps}" "${pattern}" at)
  if(NOT at EQUAL -1)
    string(APPEND found "\n  ${pattern}")
  endif()
endforeach()
if(found)
  message(FATAL_ERROR "runtime headers (${runtime_headers}) read precompute headers:${found}")
endif()
message(STATUS "runtime headers read no precompute header")
