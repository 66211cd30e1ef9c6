# A man page for each program, made by help2man from the program's own --help and --version,
# so the page can never say something the program does not (docs/cli.md is the long form).
# A cross build runs the programs through CMAKE_CROSSCOMPILING_EMULATOR (qemu-arm).
# Pages land in build/man/ and install to share/man/man1 gzip-compressed, as Debian wants.

find_program(RADAR_HELP2MAN help2man)
find_program(RADAR_GZIP gzip)

# program | NAME line | component | extra sections (help2man include file, optional)
set(RADAR_MAN_PAGES
  "lambda-radard|radar server for the IGEP Radar Lambda (SCPI over TCP)|tools|lambda-radard.h2m"
  "radar-record|record a radar server's acquisition into a recording|tools|"
  "radar-export|export a radar recording to HDF5, CSV or NumPy|tools|"
  "radar-map|build an occupancy map from a radar recording or a simulated drive|tools|"
  "radar-characterize|run a guided sensor characterization (beam pattern, range accuracy, materials)|tools|"
  "radar-workbench|FMCW radar workbench for the IGEP Radar Lambda|gui|"
)

set(RADAR_MAN_PROGRAMS "")
if(NOT RADAR_HELP2MAN OR NOT RADAR_GZIP)
  message(STATUS "man pages: help2man not found, no man pages (scripts/install-deps.sh installs it)")
  return()
endif()
if(CMAKE_CROSSCOMPILING AND NOT CMAKE_CROSSCOMPILING_EMULATOR)
  message(STATUS "man pages: cross build without CMAKE_CROSSCOMPILING_EMULATOR, no man pages")
  return()
endif()

# help2man runs its argument as a command; the emulator needs a wrapper script to do that.
function(radar_man_runner program out)
  if(CMAKE_CROSSCOMPILING)
    list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " emulator)
    set(runner ${CMAKE_BINARY_DIR}/man/run/${program})
    file(GENERATE OUTPUT ${runner} CONTENT "#!/bin/sh\nexec ${emulator} $<TARGET_FILE:${program}> \"$@\"\n"
      FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
    set(${out} ${runner} PARENT_SCOPE)
  else()
    set(${out} $<TARGET_FILE:${program}> PARENT_SCOPE)
  endif()
endfunction()

set(pages "")
foreach(entry IN LISTS RADAR_MAN_PAGES)
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 0 program)
  list(GET fields 1 name)
  list(GET fields 2 component)
  list(GET fields 3 include)
  if(NOT TARGET ${program})
    continue()
  endif()
  radar_man_runner(${program} runner)
  set(page ${CMAKE_BINARY_DIR}/man/${program}.1)
  set(extra "")
  set(depends ${program})
  if(include)
    set(extra --include=${CMAKE_CURRENT_SOURCE_DIR}/${include})
    list(APPEND depends ${CMAKE_CURRENT_SOURCE_DIR}/${include})
  endif()
  # No display, no user settings and the C locale: the page is the same on every machine.
  add_custom_command(OUTPUT ${page}.gz
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/man
    COMMAND ${CMAKE_COMMAND} -E env LC_ALL=C LANGUAGE= QT_QPA_PLATFORM=offscreen
      ${RADAR_HELP2MAN} --no-info --section=1 --name=${name} ${extra} --output=${page} ${runner}
    COMMAND ${RADAR_GZIP} -9nf ${page}
    DEPENDS ${depends}
    COMMENT "Man page ${program}.1 from ${program} --help"
    VERBATIM)
  list(APPEND pages ${page}.gz)
  list(APPEND RADAR_MAN_PROGRAMS ${program})
  install(FILES ${page}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT ${component})
endforeach()
add_custom_target(manpages ALL DEPENDS ${pages})
