# radar_set_warnings(target): the project's warning and sanitizer flags, applied per target so
# that third-party headers found through imported targets stay out of -Werror territory.
include(${CMAKE_CURRENT_LIST_DIR}/RadarSanitizers.cmake)

function(radar_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  radar_apply_sanitizers(${target})
endfunction()
