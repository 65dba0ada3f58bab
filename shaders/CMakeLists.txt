# Compiles the GLSL shaders (compute, and the preview renderer's vertex and fragment
# stages) with glslang into SPIR-V (.spv, checked by spirv-val in the tests) and C
# headers (embedded in the library), both in the build tree. The batch passes read
# through buffer device addresses, Vulkan 1.2; the rest needs 1.1.
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
set(shader_headers)
set(spirv_files)
file(GLOB shader_includes ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
foreach(file deform.comp normals.comp deform_batch.comp normals_batch.comp preview.vert preview.frag)
  set(target_env vulkan1.1)
  if(file MATCHES "_batch")
    set(target_env vulkan1.2)
  endif()
  string(REPLACE "." "_" name ${file})
  string(REPLACE "_comp" "" name ${name})
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  set(spv ${CMAKE_CURRENT_BINARY_DIR}/${name}.spv)
  set(hdr ${CMAKE_CURRENT_BINARY_DIR}/${name}_spv.h)
  add_custom_command(
    OUTPUT ${spv} ${hdr}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env ${target_env} -I${CMAKE_CURRENT_SOURCE_DIR} -o ${spv} ${src}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env ${target_env} -I${CMAKE_CURRENT_SOURCE_DIR} --vn fd_spirv_${name} -o ${hdr} ${src}
    DEPENDS ${src} ${shader_includes}
    COMMENT "glslang: ${file}"
    VERBATIM)
  list(APPEND shader_headers ${hdr})
  list(APPEND spirv_files ${spv})
endforeach()
add_custom_target(facedrive_shaders DEPENDS ${shader_headers})
# The .spv files, for spirv-val in the tests.
set(FACEDRIVE_SPIRV_FILES ${spirv_files} PARENT_SCOPE)
add_library(facedrive_shader_headers INTERFACE)
add_dependencies(facedrive_shader_headers facedrive_shaders)
target_include_directories(facedrive_shader_headers INTERFACE ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
