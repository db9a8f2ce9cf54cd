# The verification testbed in `make test`: the quick set of every registered problem
# folder (verification/*/verify.toml, one test each, same acceptance logic as
# `make verify`), the testbed's own unit tests, and the proof that it catches a
# degraded scheme.
set(CESF_PY /usr/bin/python3)
file(GLOB CESF_VERIFY_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/verification/*/verify.toml)
foreach(f ${CESF_VERIFY_FILES})
  get_filename_component(dir ${f} DIRECTORY)
  get_filename_component(folder ${dir} NAME)
  add_test(NAME verify_quick_${folder}
    COMMAND ${CESF_PY} ${CMAKE_SOURCE_DIR}/convergence/verify.py --quick --jobs 1 --only ${folder}
            --build ${CMAKE_BINARY_DIR} --out ${CMAKE_BINARY_DIR}/verify-quick/${folder})
  set_tests_properties(verify_quick_${folder} PROPERTIES TIMEOUT 900)
endforeach()

add_test(NAME verify_unit COMMAND ${CESF_PY} ${CMAKE_SOURCE_DIR}/tests/scripts/test_cesfverify.py
         ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-verify/unit)
add_test(NAME verify_catches_degraded_scheme
  COMMAND ${CESF_PY} ${CMAKE_SOURCE_DIR}/tests/scripts/check_verify_degraded.py
          ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/test-verify/degraded)
set_tests_properties(verify_catches_degraded_scheme PROPERTIES TIMEOUT 300)

# Scheme comparison: Sod's quick set with three face solvers side by side (compare.md,
# the error-against-cost figure, variants cached apart, a bad value refused first).
add_test(NAME verify_compare_solvers
  COMMAND ${CESF_PY} ${CMAKE_SOURCE_DIR}/tests/scripts/check_verify_compare.py
          ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/test-verify/compare)
set_tests_properties(verify_compare_solvers PROPERTIES TIMEOUT 300 PROCESSORS 2)
