# examples/python/: PyVISA + NumPy scripts for lab users. The test runs each of them against a
# real lambda-radard (sim) and checks what it prints, so the examples never rot.
if(RADAR_BUILD_TESTS AND TARGET lambda-radard AND TARGET radar-record AND TARGET radar-export)
  add_test(NAME examples.python
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/examples_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  # 77: python3's pyvisa-py, numpy, matplotlib or h5py missing (scripts/install-deps.sh installs them).
  set_tests_properties(examples.python PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77)
endif()
