# The programs. Each lives in its own folder with its own target:
#   workbench/ radar-workbench (Qt GUI)     record/ radar-record     export/ radar-export
#   map/       radar-map                characterize/ radar-characterize
# clitools/ radar_clitools: what the command-line programs share (stop signal, token file).
foreach(program clitools record export map characterize)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${program}/CMakeLists.txt)
    add_subdirectory(${program})
  endif()
endforeach()
# wizards/ radar_wizards: the characterization wizards the workbench links.
if(RADAR_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/wizards/CMakeLists.txt)
  add_subdirectory(wizards)
endif()
if(RADAR_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/workbench/CMakeLists.txt)
  add_subdirectory(workbench)
endif()
