# Whole-program tests of the cesf command line.

# Every bad deck must fail `cesf check` with exit status 2 and name its key and line.
file(GLOB CESF_BAD_DECKS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/decks/bad/*.toml)
foreach(deck ${CESF_BAD_DECKS})
  get_filename_component(name ${deck} NAME_WE)
  add_test(NAME cli_bad_deck_${name}
    COMMAND ${CMAKE_COMMAND} -DCESF=$<TARGET_FILE:cesf> -DDECK=${deck}
            -P ${CMAKE_SOURCE_DIR}/tests/scripts/check_bad_deck.cmake)
endforeach()

# An unknown subcommand is bad input (exit 2) and is named, with the ones there are.
add_test(NAME cli_unknown_subcommand
  COMMAND ${CMAKE_COMMAND} -DCESF=$<TARGET_FILE:cesf> -DARGS=frobnicate -DRC=2
          "-DEXPECT=unknown subcommand \"frobnicate\": allowed run, check, deck-reference"
          -P ${CMAKE_SOURCE_DIR}/tests/scripts/check_cli.cmake)

# The good decks pass `cesf check` (the failing ones too: their input is valid).
file(GLOB CESF_GOOD_DECKS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/decks/good/*.toml
  ${CMAKE_SOURCE_DIR}/tests/decks/failing/*.toml ${CMAKE_SOURCE_DIR}/examples/*.toml
  ${CMAKE_SOURCE_DIR}/verification/*/*.toml)
list(FILTER CESF_GOOD_DECKS EXCLUDE REGEX ".*/verify\\.toml$")  # problem files, not decks
foreach(deck ${CESF_GOOD_DECKS})
  get_filename_component(name ${deck} NAME_WE)
  add_test(NAME cli_check_${name} COMMAND cesf check ${deck})
endforeach()

add_test(NAME cli_version COMMAND cesf --version)
set_tests_properties(cli_version PROPERTIES PASS_REGULAR_EXPRESSION "cesf [0-9]+\\.[0-9]+")
add_test(NAME cli_help_run COMMAND cesf run --help)
set_tests_properties(cli_help_run PROPERTIES PASS_REGULAR_EXPRESSION "--set")
add_test(NAME cli_unknown_option COMMAND cesf run --no-such-flag x.toml)
set_tests_properties(cli_unknown_option PROPERTIES WILL_FAIL TRUE)

# The same for the fluid: a 2D blast (reflecting and outflow faces, 12 Riemann solves
# per cell in every box) is bitwise the same on 1 and 2 ranks and for 8- and 32-cell boxes.
add_test(NAME cli_fluid_run_outputs
  COMMAND ${CMAKE_COMMAND} -DCESF=$<TARGET_FILE:cesf> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
          -DPYTHON=/usr/bin/python3 -DSRC=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_BINARY_DIR}/test-runs-fluid
          -DDECK=${CMAKE_SOURCE_DIR}/verification/spherical-blast/blast-2d.toml -DCELLS=[40,40] -DTEND=0.05
          -P ${CMAKE_SOURCE_DIR}/tests/scripts/check_run.cmake)
set_tests_properties(cli_fluid_run_outputs PROPERTIES PROCESSORS 2 TIMEOUT 300
  ENVIRONMENT "${CESF_MPIEXEC_ENV}")

# docs/deck-reference.md is what `cesf deck-reference` prints today.
add_test(NAME docs_deck_reference_current
  COMMAND ${CMAKE_COMMAND} -DCESF=$<TARGET_FILE:cesf> -DDOC=${CMAKE_SOURCE_DIR}/docs/deck-reference.md
          -P ${CMAKE_SOURCE_DIR}/tests/scripts/check_deck_reference.cmake)

# A whole run, serial, with small boxes and on two ranks (check_run.cmake): the outputs
# exist, the summary is complete, and the final plotfiles hold the same values bit for
# bit. Extra arguments: -DDECK=... -DCELLS=... -DTEND=... for another deck.
function(cesf_run_outputs_test name work)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DCESF=$<TARGET_FILE:cesf> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
            -DPYTHON=/usr/bin/python3 -DSRC=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_BINARY_DIR}/${work} ${ARGN}
            -P ${CMAKE_SOURCE_DIR}/tests/scripts/check_run.cmake)
  set_tests_properties(${name} PROPERTIES PROCESSORS 2 TIMEOUT 300 ENVIRONMENT "${CESF_MPIEXEC_ENV}")
endfunction()

# The default scene (2D advection).
cesf_run_outputs_test(cli_run_outputs test-runs)
# VOF in 3D shear with the flux polyhedra (the deformation sphere at 16³ to t = 1.5, the
# sheet at its thinnest): planes, back-traced corners and fluxes across box and rank
# boundaries, the mixed-cell counts summed over ranks.
cesf_run_outputs_test(cli_vof_run_outputs test-runs-vof
  -DDECK=${CMAKE_SOURCE_DIR}/verification/interface-advection/deformation-sphere-3d.toml -DCELLS=[16,16,16] -DTEND=1.5
  "-DSETS=vof.flux=polyhedra")
# The deformation sphere's error at any time against exact fractions by back-tracing
# (verification/interface-advection/sheet_error.py): a whole period at 16³ agrees with the
# run's own shape error within the tool's sampling error, and a short run at 32³ tells
# the field from a wrong one (check_sheet_error.py states the bounds).
add_test(NAME vof_sheet_error_tool
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/check_sheet_error.py $<TARGET_FILE:cesf>
          ${CMAKE_SOURCE_DIR}/verification/interface-advection/deformation-sphere-3d.toml ${CMAKE_BINARY_DIR}/test-sheet-error)
set_tests_properties(vof_sheet_error_tool PROPERTIES TIMEOUT 120)
# The solid: the oblique shear wave beyond yield (plastic flow, the curl correction with
# its ghost exchange, the constraint measures).
cesf_run_outputs_test(cli_solid_run_outputs test-runs-solid
  -DDECK=${CMAKE_SOURCE_DIR}/verification/solid-hard/shear-oblique-2d.toml -DCELLS=[16,16] -DTEND=0.5)
# The coupled run (Table II, inert, copper and gas as two phases), the interface crossing
# box boundaries.
cesf_run_outputs_test(cli_coupled_run_outputs test-runs-coupled
  -DDECK=${CMAKE_SOURCE_DIR}/verification/solid-fluid/table2-inert-coupled.toml -DCELLS=[100] -DTEND=5.0)
# Rank and layout invariance of the coupled step in 2D and 3D: bitwise the same on one
# rank with 32- and 8-cell boxes and on two ranks with 16-cell boxes. The oblique
# interfaces of Tables II and III at 30° (interfaces, apertures and redistribution across
# box and rank boundaries), 49 and 42 steps; the triple junction, three phases in a cell,
# to t = 15 (285 steps); the contained explosion at 56 x 32 x 32 for its first nine steps
# (three phases, the detonation reaching the copper).
cesf_run_outputs_test(cli_coupled_30deg_run_outputs test-runs-coupled-30deg
  -DDECK=${CMAKE_SOURCE_DIR}/verification/solid-fluid/table2-inert-coupled-30deg.toml -DCELLS=[60,60] -DTEND=10.0)
cesf_run_outputs_test(cli_coupled_table3_30deg_run_outputs test-runs-coupled-t3-30deg
  -DDECK=${CMAKE_SOURCE_DIR}/verification/solid-vacuum/table3-coupled-30deg.toml -DCELLS=[75,60] -DTEND=10.0)
cesf_run_outputs_test(cli_triple_junction_run_outputs test-runs-triple-junction
  -DDECK=${CMAKE_SOURCE_DIR}/verification/three-phase/triple-junction.toml -DCELLS=[40,40] -DTEND=15.0
  "-DSETS=grid.max_box_size=32")
# Boxes far from the interface take the single-phase update (CoupledLevel::findPureBoxes):
# with 32-, 8- and 16-cell boxes different boxes are filled (a margin of 3 cells: the
# single-phase update) and pure (9 cells: its CTU without masks too), and the results must
# not see which (Sod at 30° on 128², two phases of one gas).
cesf_run_outputs_test(cli_coupled_pure_boxes_run_outputs test-runs-coupled-pure
  -DDECK=${CMAKE_SOURCE_DIR}/bench/decks/sod-2d-coupled.toml -DCELLS=[128,128] -DTEND=0.1)
# And the same runs with every box on the cut-cell path (coupled.box_shortcuts = "none"):
# bitwise the same, on Sod at 30° (two gases, 8-cell boxes on 128²: filled and pure boxes)
# and Table II along the 3D diagonal (copper and gas, 8-cell boxes on 32³: filled boxes;
# the solid's pure margin is wider than the regions one phase fills there).
function(cesf_shortcuts_test name work)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DCESF=$<TARGET_FILE:cesf> -DPYTHON=/usr/bin/python3 -DSRC=${CMAKE_SOURCE_DIR}
            -DWORK=${CMAKE_BINARY_DIR}/${work} ${ARGN} -P ${CMAKE_SOURCE_DIR}/tests/scripts/check_shortcuts.cmake)
  set_tests_properties(${name} PROPERTIES TIMEOUT 300)
endfunction()
cesf_shortcuts_test(cli_coupled_shortcuts_2d test-shortcuts-2d
  -DDECK=${CMAKE_SOURCE_DIR}/bench/decks/sod-2d-coupled.toml -DCELLS=[128,128] -DTEND=0.1 "-DSETS=grid.max_box_size=8"
  -DNEED_PURE=1)
cesf_shortcuts_test(cli_coupled_shortcuts_3d test-shortcuts-3d
  -DDECK=${CMAKE_SOURCE_DIR}/verification/solid-fluid/table2-inert-coupled-diagonal-3d.toml -DCELLS=[32,32,32]
  -DTEND=5.0 "-DSETS=grid.max_box_size=8")
# The same along the 3D body diagonal (Tables II and III at 24³: the plane meets every
# boundary face; 18 and 17 steps).
cesf_run_outputs_test(cli_coupled_diagonal_3d_run_outputs test-runs-coupled-diagonal
  -DDECK=${CMAKE_SOURCE_DIR}/verification/solid-fluid/table2-inert-coupled-diagonal-3d.toml -DCELLS=[24,24,24]
  -DTEND=10.0)
cesf_run_outputs_test(cli_coupled_table3_diagonal_3d_run_outputs test-runs-coupled-t3-diagonal
  -DDECK=${CMAKE_SOURCE_DIR}/verification/solid-vacuum/table3-coupled-diagonal-3d.toml -DCELLS=[24,24,24]
  -DTEND=10.0)
cesf_run_outputs_test(cli_can_run_outputs test-runs-can
  -DDECK=${CMAKE_SOURCE_DIR}/verification/contained-explosion/can-quarter.toml -DCELLS=[56,32,32] -DTEND=0.5
  "-DSETS=output.plot_times=[]")

# Mirror invariance of the coupled run: Table II (inert) with the copper on the left and,
# mirrored, on the right gives mirror images. Not bitwise (the frames of eq. 123 for ±x,
# the order of sums): round-off over 100 steps of strong shocks, amplified where limiters
# and upwind choices switch (measured 1.3e-12 of a field's range); an asymmetry of the
# method (a sign, an index) shows at 1e-3 or more. Tolerance 1e-10.
add_test(NAME coupled_mirror_table2
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/check_mirror.py $<TARGET_FILE:cesf>
          ${CMAKE_SOURCE_DIR}/verification/solid-fluid/table2-inert-coupled.toml
          ${CMAKE_SOURCE_DIR}/verification/solid-fluid/table2-inert-coupled-mirror.toml 100
          ${CMAKE_BINARY_DIR}/test-coupled-mirror 1e-10)

# The coupled run of two gases (a tracked interface between γ = 1.4 and 2.85) on a 1D, a
# 2D and a 3D grid, uniform in y and z: every row of the 2D and 3D runs is the 1D run's,
# to round-off of the different operation order (measured 2.7e-12 of a field's range;
# the tolerance 1e-10 is far below any D-dependent error of the method, O(1e-3)).
add_test(NAME coupled_dims_two_gases
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/check_dims.py $<TARGET_FILE:cesf>
          ${CMAKE_SOURCE_DIR}/verification/coupled-pairs/two-gases.toml 100 200 ${CMAKE_BINARY_DIR}/test-coupled-dims 1e-10)

# The 1D hard cases of the solid (verification/solid-hard/): 10^4 steps each of a 5 km/s
# impact and of a release to 12 GPa of tension, without a failed step; in 1D the
# constraints hold to round-off (1e-13: a few hundred ulps of O(1) determinants).
foreach(case impact-5 release-strong)
  add_test(NAME solid_hard_${case}
    COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/check_solid_hard.py $<TARGET_FILE:cesf>
            ${CMAKE_SOURCE_DIR}/verification/solid-hard/${case}.toml ${CMAKE_BINARY_DIR}/test-solid-hard/${case} 1e-13)
  set_tests_properties(solid_hard_${case} PROPERTIES TIMEOUT 600)
endforeach()

# The 2D hard case of the solid: copper in a closed square, a diagonal impact, 1000 of its
# 10^4 steps (with solid.traction_increment = false and without
# solid.return_corrected_states the run fails at step 548), every state admissible
# (checked by the run).
add_test(NAME solid_hard_closed_box_diagonal_2d
  COMMAND $<TARGET_FILE:cesf> run ${CMAKE_SOURCE_DIR}/verification/solid-hard/closed-box-diagonal-2d.toml
          --set run.max_steps=1000 --set output.plot_interval=1000 --out ${CMAKE_BINARY_DIR}/test-solid-hard/closed-box -q)
set_tests_properties(solid_hard_closed_box_diagonal_2d PROPERTIES TIMEOUT 300)
# The 2D shear band: copper in a closed square, its left half moving down, 1500 of its
# 10^4 steps, every state admissible (checked by the run). With the corrected face states'
# traction recomputed from the model (solid.traction_increment = false) a grid-scale mode
# grows along the band and the run fails at step 136 (976 with the corrected states
# returned to the yield surface).
add_test(NAME solid_hard_shear_band_2d
  COMMAND $<TARGET_FILE:cesf> run ${CMAKE_SOURCE_DIR}/verification/solid-hard/shear-band-2d.toml
          --set run.max_steps=1500 --set output.plot_interval=1500 --out ${CMAKE_BINARY_DIR}/test-solid-hard/shear-band -q)
set_tests_properties(solid_hard_shear_band_2d PROPERTIES TIMEOUT 300)

# An output folder that cannot be made is bad input (exit 2) on one rank and on two,
# where no rank may wait for the one that failed (the timeout turns a hang into a failure).
foreach(np 1 2)
  add_test(NAME cli_bad_out_np${np}
    COMMAND ${CMAKE_COMMAND} -DCESF=$<TARGET_FILE:cesf> -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DNP=${np}
            -DDECK=${CMAKE_SOURCE_DIR}/verification/solid-impacts/impact-0p1.toml -DOUT=/proc/cesf-cannot-write-here
            -P ${CMAKE_SOURCE_DIR}/tests/scripts/check_bad_out.cmake)
  set_tests_properties(cli_bad_out_np${np} PROPERTIES TIMEOUT 60 PROCESSORS ${np} ENVIRONMENT "${CESF_MPIEXEC_ENV}")
endforeach()

# A run that fails (tests/decks/failing/fluid_vacuum.toml: a cell empties) leaves its
# record on one rank and on two (summary.json "failed" with step, time, cell, position,
# phase, state; run.log; the failing state's plotfile; the terminal once), the same on
# both rank counts; run.max_steps before t_end is "stopped". The timeout turns a rank
# that waits for a failed one into a failure.
add_test(NAME cli_failed_run_record
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/check_failed_run.py $<TARGET_FILE:cesf>
          ${MPIEXEC_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/decks/failing/fluid_vacuum.toml
          ${CMAKE_SOURCE_DIR}/verification/shock-tubes/sod.toml ${CMAKE_BINARY_DIR}/test-failed-run)
set_tests_properties(cli_failed_run_record PROPERTIES TIMEOUT 240 PROCESSORS 2 ENVIRONMENT "${CESF_MPIEXEC_ENV}")

# Under mpirun with redirected output the log lines replace the progress bar.
add_test(NAME cli_mpi_redirected_log_lines
  COMMAND ${CMAKE_COMMAND} -DCESF=$<TARGET_FILE:cesf> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
          -DDECK=${CMAKE_SOURCE_DIR}/verification/shock-tubes/sod.toml -DOUT=${CMAKE_BINARY_DIR}/test-mpi-log-lines
          -P ${CMAKE_SOURCE_DIR}/tests/scripts/check_mpi_log_lines.cmake)
set_tests_properties(cli_mpi_redirected_log_lines PROPERTIES TIMEOUT 120 PROCESSORS 2 ENVIRONMENT "${CESF_MPIEXEC_ENV}")

# The coupled solver with the interface at 30° to a 2D grid (Table II inert, coupled.normal)
# is as accurate along the normal as the 1D run at the same cell size (check_oblique.py).
add_test(NAME coupled_oblique_table2_30deg
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/check_oblique.py $<TARGET_FILE:cesf>
          $<TARGET_FILE:cesf-exact> ${CMAKE_SOURCE_DIR}/verification/solid-fluid/table2-inert-coupled-30deg.toml
          ${CMAKE_SOURCE_DIR}/verification/solid-fluid/table2-inert-coupled.toml 100 ${CMAKE_BINARY_DIR}/test-coupled-oblique
          50,60)
set_tests_properties(coupled_oblique_table2_30deg PROPERTIES TIMEOUT 300)
# The same for Table III: the free surface of compressed copper at 30° to the grid.
add_test(NAME coupled_oblique_table3_30deg
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/check_oblique.py $<TARGET_FILE:cesf>
          $<TARGET_FILE:cesf-exact> ${CMAKE_SOURCE_DIR}/verification/solid-vacuum/table3-coupled-30deg.toml
          ${CMAKE_SOURCE_DIR}/verification/solid-vacuum/table3-coupled.toml 100 ${CMAKE_BINARY_DIR}/test-coupled-oblique-3
          50,60)
set_tests_properties(coupled_oblique_table3_30deg PROPERTIES TIMEOUT 300)
# And Table II along a body diagonal of a 3D grid (48³ cells of 2.5 mm; about 2 minutes).
add_test(NAME coupled_oblique_table2_diagonal_3d
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/check_oblique.py $<TARGET_FILE:cesf>
          $<TARGET_FILE:cesf-exact> ${CMAKE_SOURCE_DIR}/verification/solid-fluid/table2-inert-coupled-diagonal-3d.toml
          ${CMAKE_SOURCE_DIR}/verification/solid-fluid/table2-inert-coupled.toml 40 ${CMAKE_BINARY_DIR}/test-coupled-oblique-3d
          60,60,60)
set_tests_properties(coupled_oblique_table2_diagonal_3d PROPERTIES TIMEOUT 900)
# And Table III along the body diagonal (48³ cells; the free surface through the domain's
# centre, the tube's point s = 50 at 30 mm behind it).
add_test(NAME coupled_oblique_table3_diagonal_3d
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/check_oblique.py $<TARGET_FILE:cesf>
          $<TARGET_FILE:cesf-exact> ${CMAKE_SOURCE_DIR}/verification/solid-vacuum/table3-coupled-diagonal-3d.toml
          ${CMAKE_SOURCE_DIR}/verification/solid-vacuum/table3-coupled.toml 40 ${CMAKE_BINARY_DIR}/test-coupled-oblique-3d-t3
          42.67949192431122,42.67949192431122,42.67949192431122)
set_tests_properties(coupled_oblique_table3_diagonal_3d PROPERTIES TIMEOUT 900)

# Three-phase levels: a phase the waves do not reach changes nothing. Table II with a
# vacuum beyond the cold gas (1D) and in a corner of the 30° problem (2D) against the
# two-phase runs: equal to round-off (check_spectator.py states the bound).
add_test(NAME coupled_spectator_phase_1d
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/check_spectator.py $<TARGET_FILE:cesf>
          ${CMAKE_SOURCE_DIR}/verification/three-phase/table2-spectator-vacuum.toml
          ${CMAKE_SOURCE_DIR}/verification/solid-fluid/table2-inert-coupled.toml ${CMAKE_BINARY_DIR}/test-spectator-1d
          1,0,0 105 --set grid.hi=[130.0] --set grid.cells=[520])
set_tests_properties(coupled_spectator_phase_1d PROPERTIES TIMEOUT 120)
add_test(NAME coupled_spectator_phase_2d
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/check_spectator.py $<TARGET_FILE:cesf>
          ${CMAKE_SOURCE_DIR}/verification/three-phase/table2-30deg-spectator-vacuum.toml
          ${CMAKE_SOURCE_DIR}/verification/solid-fluid/table2-inert-coupled-30deg.toml ${CMAKE_BINARY_DIR}/test-spectator-2d
          0.8660254037844386,0.5,0 120 --set grid.cells=[60,60])
set_tests_properties(coupled_spectator_phase_2d PROPERTIES TIMEOUT 120)
# The copper ring (three phases, explosive inside, vacuum outside, ignited at the centre):
# its expansion does not depend on the angle to the grid beyond the discretization error,
# which converges (check_ring.py; 80 x 80 and 160 x 160, about a minute).
add_test(NAME coupled_copper_ring_orientation
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/check_ring.py $<TARGET_FILE:cesf>
          ${CMAKE_SOURCE_DIR}/verification/three-phase/copper-ring.toml ${CMAKE_BINARY_DIR}/test-copper-ring)
set_tests_properties(coupled_copper_ring_orientation PROPERTIES TIMEOUT 300)
# The triple junction (gas, copper, vacuum) for 1000 steps, every state admissible and the
# ledger balanced (both checked by the run). With one velocity per cell the vacuum between
# the copper and the gas sliding over it stayed trapped and the copper was compressed
# until step 414 failed; with the phases' own velocities there (coupled.phase_velocities)
# it runs 1417 steps, 2329 with the solid's corrected states returned to the yield surface
# (the deck's coupled.solid_return_corrected_states), 1965 with the corrected traction as
# an increment (coupled.solid_traction_increment), 10^4 with the extended states returned
# too (coupled.solid_return_extended_states; verification/three-phase/README.md).
add_test(NAME coupled_triple_junction_1000_steps
  COMMAND $<TARGET_FILE:cesf> run ${CMAKE_SOURCE_DIR}/verification/three-phase/triple-junction.toml
          --set run.max_steps=1000 --set output.plot_interval=1000 --out ${CMAKE_BINARY_DIR}/test-triple-junction-1000 -q)
set_tests_properties(coupled_triple_junction_1000_steps PROPERTIES TIMEOUT 300)
# The same junction for the issue's 10^4 steps with the copper elastic (its yield stress
# raised to 100 GPa, far above the 3.4 GPa of the gas): the three-phase cells, apertures,
# interface problems and redistribution hold for the whole run; ledger within 1e-12
# (10^4 steps of about an ulp each), the VOF Courant number <= 1; about 2 minutes.
add_test(NAME coupled_triple_junction_elastic_10000_steps
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/check_long_coupled.py $<TARGET_FILE:cesf>
          ${CMAKE_SOURCE_DIR}/verification/three-phase/triple-junction.toml ${CMAKE_BINARY_DIR}/test-triple-junction-elastic
          10000 1e-12 --set "material[0].sigma_Y=100" --set output.plot_interval=10000)
set_tests_properties(coupled_triple_junction_elastic_10000_steps PROPERTIES TIMEOUT 600)
# And the deck itself, plastic copper at CFL 0.7: 10^4 steps since the copper's extended
# states are returned to the yield surface (coupled.solid_return_extended_states; before
# it an extended cell against the right wall lost hyperbolicity at step 1965), with the
# corrected traction as an increment (coupled.solid_traction_increment; before it the
# copper's grid-scale plastic mode stopped the run at step 2329). Ledger and Courant as
# above (measured 3.8e-15 and 0.75); about 2–3 minutes.
add_test(NAME coupled_triple_junction_plastic_10000_steps
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/check_long_coupled.py $<TARGET_FILE:cesf>
          ${CMAKE_SOURCE_DIR}/verification/three-phase/triple-junction.toml ${CMAKE_BINARY_DIR}/test-triple-junction-plastic
          10000 1e-12 --set output.plot_interval=10000)
set_tests_properties(coupled_triple_junction_plastic_10000_steps PROPERTIES TIMEOUT 600)
# The 30° interface reaching the outflow boundary x = 100 (it used to trap a gas sliver in
# the last column, whose density grew until it went negative at step 145): the run ends
# at t = 10 with every state admissible and the ledger balanced (both checked by the run).
add_test(NAME coupled_interface_leaves_through_outflow
  COMMAND $<TARGET_FILE:cesf> run ${CMAKE_SOURCE_DIR}/verification/solid-fluid/table2-inert-coupled-30deg.toml
          --set grid.hi=[100.0,120.0] --set grid.cells=[150,180] --out ${CMAKE_BINARY_DIR}/test-outflow-crossing -q)
set_tests_properties(coupled_interface_leaves_through_outflow PROPERTIES TIMEOUT 300)
# output.plot_times: plotfiles at exactly those times (Figs. 16-18 need t = 1.30, 2.39).
add_test(NAME cli_plot_times_exact
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/check_plot_times.py $<TARGET_FILE:cesf>
          ${CMAKE_SOURCE_DIR}/verification/shock-tubes/sod.toml ${CMAKE_BINARY_DIR}/test-plot-times 0.0333,0.1)
set_tests_properties(cli_plot_times_exact PROPERTIES TIMEOUT 60)
# The contained explosion (§5.4.2) at 56 x 32 x 32 (0.6 per cell, about 3 minutes): the run
# reaches t = 4.43 with every state admissible and the ledger balanced (checked by the
# run each step), and Figs. 16-18 and the measures (detonation speed, radial expansion,
# y <-> z symmetry) are written (paper_figures/fig16-18-can.sh).
add_test(NAME can_low_resolution_figures
  COMMAND bash ${CMAKE_SOURCE_DIR}/paper_figures/fig16-18-can.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/test-can)
set_tests_properties(can_low_resolution_figures PROPERTIES TIMEOUT 900)
