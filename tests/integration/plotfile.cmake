# Plotfile round trip through yt: a small writer (run on 2 MPI ranks, so the files
# come from the collective MPI-IO path) and a Python check with yt's Chombo frontend.
add_executable(write_sample_plotfile ${CMAKE_SOURCE_DIR}/tests/tools/write_sample_plotfile.cpp)
target_link_libraries(write_sample_plotfile PRIVATE cesf_lib)

add_test(NAME yt_roundtrip
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/integration/yt_roundtrip.py
          ${CMAKE_BINARY_DIR}/test_output/yt_roundtrip --
          ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe --allow-run-as-root
          $<TARGET_FILE:write_sample_plotfile> ${CMAKE_BINARY_DIR}/test_output/yt_roundtrip)
set_tests_properties(yt_roundtrip PROPERTIES PROCESSORS 2 TIMEOUT 300 LABELS "io;yt"
  ENVIRONMENT "${CESF_MPIEXEC_ENV}")

# The README's yt snippet runs as printed (units mm and µs, origin = "native").
add_test(NAME readme_yt_snippet
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/check_readme_yt.py ${CMAKE_SOURCE_DIR}
          $<TARGET_FILE:cesf> ${CMAKE_BINARY_DIR}/test-readme-yt)
