# Checks that every header of facedrive::runtime and facedrive::vulkan (what an embedder of
# baked rigs includes) pulls in none of the precompute: no Eigen module beyond Core, no
# geodesic solver, no precompute stage (run by ctest: cmake -DCXX=<compiler>
# -DINCLUDES=<dirs> -DRUNTIME_INCLUDE=<dir> -DVULKAN_INCLUDE=<dir> -DOUT=<dir> -P check_runtime_headers.cmake).
# The compiler lists every header the translation unit reads (-M).
file(GLOB runtime_headers RELATIVE ${RUNTIME_INCLUDE} ${RUNTIME_INCLUDE}/facedrive/runtime/*.h ${RUNTIME_INCLUDE}/facedrive/core/*.h)
file(GLOB vulkan_headers RELATIVE ${VULKAN_INCLUDE} ${VULKAN_INCLUDE}/facedrive/vulkan/*.h)
list(APPEND runtime_headers ${vulkan_headers})
set(forbidden Eigen/src/SparseCore Eigen/src/SparseCholesky Eigen/src/Cholesky Eigen/src/OrderingMethods Eigen/src/SparseLU
              Eigen/src/LU Eigen/src/QR Eigen/src/SVD Eigen/src/IterativeLinearSolvers facedrive/numerics/ facedrive/mesh/
              facedrive/geodesics/ facedrive/precompute/ facedrive/capture/ facedrive/io/)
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
