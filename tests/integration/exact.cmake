# Whole-program tests of cesf-exact and of the figure script built on it.

# The paper's two 1D problems: exit 0, the four outputs, a consistent wave report.
foreach(p "table2;solid-fluid/table2.toml" "table3;solid-vacuum/table3.toml")
  list(GET p 0 name)
  list(GET p 1 deck)
  add_test(NAME exact_${name}
    COMMAND ${CMAKE_COMMAND} -DEXACT=$<TARGET_FILE:cesf-exact> -DPYTHON=/usr/bin/python3
            -DSRC=${CMAKE_SOURCE_DIR} -DDECK=${CMAKE_SOURCE_DIR}/verification/${deck}
            -DWORK=${CMAKE_BINARY_DIR}/test-exact/${name}
            -P ${CMAKE_SOURCE_DIR}/tests/scripts/check_exact.cmake)
endforeach()

# A deck without [riemann] is bad input for cesf-exact (exit status 2, says why).
add_test(NAME exact_needs_riemann COMMAND cesf-exact ${CMAKE_SOURCE_DIR}/examples/advection-2d.toml
         --out ${CMAKE_BINARY_DIR}/test-exact/none)
set_tests_properties(exact_needs_riemann PROPERTIES WILL_FAIL TRUE)
add_test(NAME exact_needs_riemann_message COMMAND ${CMAKE_COMMAND} -E env
         $<TARGET_FILE:cesf-exact> ${CMAKE_SOURCE_DIR}/examples/advection-2d.toml --out ${CMAKE_BINARY_DIR}/test-exact/none)
set_tests_properties(exact_needs_riemann_message PROPERTIES PASS_REGULAR_EXPRESSION "no \\[riemann\\] section")

# The figure script regenerates the exact-solution PNGs of Tables II and III.
add_test(NAME figures_exact_riemann
  COMMAND ${CMAKE_SOURCE_DIR}/paper_figures/exact-riemann.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/test-figures)
set_tests_properties(figures_exact_riemann PROPERTIES PASS_REGULAR_EXPRESSION "table3-exact.png")

# `make figures` reuses a figure whose inputs (binaries, script, decks) did not change.
add_test(NAME figures_reused_when_unchanged
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/check_figures_cache.py ${CMAKE_SOURCE_DIR}
          ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/test-figures-cache)
