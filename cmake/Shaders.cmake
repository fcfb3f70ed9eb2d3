# vkclouds_embed_shaders(<target> FUNCTION <qualified::name> SOURCES <file.stage.glsl>...
#                        [INCLUDES <folder>...])
#
# Compiles each GLSL file with glslangValidator for Vulkan 1.3 (stage from the
# name: tonemap.frag.glsl is a fragment shader) and embeds the SPIR-V words
# into <target>, so executables find their shaders whatever the working
# directory. The generated lookup function has the signature
#   std::span<const std::uint32_t> <qualified::name>(std::string_view shader)
# where `shader` is the file name without ".glsl" (e.g. "tonemap.frag").
# `#include "x"` looks beside the including file first, then in INCLUDES
# (each owner's shaders folder, whose shared/ holds the C++/GLSL headers).
# Include dependencies come from glslang's depfile, so editing a shared
# header recompiles exactly the shaders that include it.
function(vkclouds_embed_shaders target)
  cmake_parse_arguments(ARG "" "FUNCTION" "SOURCES;INCLUDES" ${ARGN})
  set(include_flags "")
  foreach(folder ${ARG_INCLUDES})
    list(APPEND include_flags -I${folder})
  endforeach()
  set(spirv_files "")
  # glslang does not create the output's folder (a lone `--target` build has nothing else that would).
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/spirv)
  foreach(source ${ARG_SOURCES})
    get_filename_component(source ${source} ABSOLUTE)
    get_filename_component(file_name ${source} NAME)
    string(REGEX REPLACE "\\.glsl$" "" shader_name ${file_name})
    string(REGEX MATCH "[^.]+$" stage ${shader_name})
    set(spirv ${CMAKE_CURRENT_BINARY_DIR}/spirv/${shader_name}.spv)
    add_custom_command(
      OUTPUT ${spirv}
      COMMAND ${GLSLANG_VALIDATOR} --quiet --target-env vulkan1.3 -S ${stage}
              ${include_flags} --depfile ${spirv}.d -o ${spirv} ${source}
      MAIN_DEPENDENCY ${source}
      DEPFILE ${spirv}.d
      COMMENT "Compiling shader ${shader_name}"
      VERBATIM)
    list(APPEND spirv_files ${spirv})
  endforeach()

  set(generated ${CMAKE_CURRENT_BINARY_DIR}/${target}_embedded_spirv.cpp)
  add_custom_command(
    OUTPUT ${generated}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${generated} -DFUNCTION=${ARG_FUNCTION}
            "-DINPUTS=${spirv_files}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedSpirv.cmake
    DEPENDS ${spirv_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedSpirv.cmake
    COMMENT "Embedding SPIR-V into ${target}"
    VERBATIM)
  target_sources(${target} PRIVATE ${generated})
endfunction()
