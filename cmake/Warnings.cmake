# vkclouds_warnings(<target>): the warning set every first-party target builds with.
# -Wno-missing-field-initializers: `VkFooInfo info{VK_STRUCTURE_TYPE_FOO_INFO};`
# zero-fills the rest on purpose; it is the idiom for Vulkan structs.
function(vkclouds_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion -Wno-missing-field-initializers -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
    -Woverloaded-virtual)
  if(VKCLOUDS_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
