# radar_set_warnings(target): the project's warning and sanitizer flags, applied per target so
# that third-party headers found through imported targets stay out of -Werror territory.
function(radar_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(RADAR_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# Sanitizers must be on the link line of every executable too, not only the libraries.
if(RADAR_SANITIZE)
  add_link_options(-fsanitize=address,undefined)
endif()
