# deal.II-style tests: NAME.prm[.in] runs `cellfront NAME.prm`, NAME.cc is a
# program linked against the library; stdout is compared with NAME.output by
# numdiff. NAME.mpirun=2.output runs the same on two ranks.
set(TEST_TARGET cellfront)
set(TEST_LIBRARIES cellfront_lib)
set(TEST_TIME_LIMIT 900)
# Every printed number is compared relatively (numdiff-relative says why).
set(NUMDIFF_EXECUTABLE ${CMAKE_CURRENT_SOURCE_DIR}/numdiff-relative
  CACHE FILEPATH "numdiff with relative tolerances only" FORCE)
# Open MPI refuses root without these; harmless otherwise.
set(DEAL_II_MPIEXEC_PREFLAGS "--allow-run-as-root;--oversubscribe")
deal_ii_pickup_tests()
# A .cc test with a .mpirun=2 variant builds one executable for both; with
# ctest -j2 both variants may try to build it at once (deal.II orders only
# the MPI variants among themselves). Run the MPI variant after the serial.
file(GLOB _mpi_outputs RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/*.mpirun=2.output)
foreach(_output ${_mpi_outputs})
  string(REPLACE ".mpirun=2.output" "" _name ${_output})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_name}.cc)
    set_tests_properties(tests/${_name}.mpirun=2.release PROPERTIES
      DEPENDS tests/${_name}.release)
  endif()
endforeach()

add_test(NAME print_parameters COMMAND cellfront --print-parameters)
set_tests_properties(print_parameters PROPERTIES
  PASS_REGULAR_EXPRESSION "subsection flow solver.*set convection")
# A 3D scene has a channel width and the sides front and back, which the 2D
# listing lacks; the JSON form is deal.II's and names the same entries.
add_test(NAME print_parameters_3d COMMAND cellfront --print-parameters 3)
set_tests_properties(print_parameters_3d PROPERTIES
  PASS_REGULAR_EXPRESSION "set dimension *= 3.*subsection front.*set channel width"
  FAIL_REGULAR_EXPRESSION "cellfront: error")
add_test(NAME print_parameters_json COMMAND cellfront --print-parameters json 3)
set_tests_properties(print_parameters_json PROPERTIES
  PASS_REGULAR_EXPRESSION "\"flow solver\":.*\"channel width\":"
  FAIL_REGULAR_EXPRESSION "cellfront: error")
add_test(NAME print_parameters_unknown_word
  COMMAND cellfront --print-parameters 4)
set_tests_properties(print_parameters_unknown_word PROPERTIES
  PASS_REGULAR_EXPRESSION "cellfront: error: --print-parameters 4: the allowed words")

# A script test: `bash SCRIPT PROGRAM SOURCE_DIR` passes when it prints
# "OK_LINE" and no "FAILED".
function(cellfront_script_test name script program ok_line)
  add_test(NAME ${name}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}
            $<TARGET_FILE:${program}> ${CMAKE_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES
    PASS_REGULAR_EXPRESSION "${ok_line}"
    FAIL_REGULAR_EXPRESSION "FAILED")
endfunction()

# Bad input must stop before any work with a message that names the entry
# (its subsection path) and the allowed range or the reason: one case per
# line of input_validation/cases.txt (NAME | REGEX), each a small
# input_validation/NAME.prm, all in this one test (about 1 s per case, two
# at a time); it prints one line per case.
cellfront_script_test(input_validation input_validation.sh
  cellfront "input validation: all [0-9]+ cases refused before any work")

# Parameter fuzzing: 320 mutants of ten shipped scenes (2D and 3D, fixed
# seed), each with one entry set to a hostile value, on the scenes shortened
# to two steps on a coarse mesh without output: each must be refused with a
# "cellfront: error:" line or run to its end, none may crash (signal, abort,
# uncaught exception, deal.II assertion, 60 s). Two mutants at a time.
add_test(NAME input_fuzz
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/parameter_fuzz.py
          $<TARGET_FILE:cellfront> ${CMAKE_SOURCE_DIR})
set_tests_properties(input_fuzz PROPERTIES
  PASS_REGULAR_EXPRESSION "fuzz: [0-9]+ mutants, [0-9]+ refused, [0-9]+ ran, 0 crashed"
  FAIL_REGULAR_EXPRESSION "FAILED|crash:"
  PROCESSORS 2)

# The output directory: a rerun removes the files of an earlier run (only
# those this program writes) and says so; a write failure during the run
# (the directory removed) names the file and stops with status 1.
cellfront_script_test(output_directory output_directory.sh
  cellfront "output directory checks: OK")

# Capsule in shear: tank-treading (D rises and levels off, grows with G, area
# conserved), from two short coarse runs.
cellfront_script_test(capsule_shear.tank_treading capsule_tank_treading.sh
  cellfront "tank-treading checks: OK")
# Breyiannis & Pozrikidis (2000), Hookean capsule at G = 0.4 to kt = 2: D
# within 2% of their curve.
# The 3D capsule at Ca = 0.2 (finest cells R/4, to kt = 2): D within 7% of
# Ramanujan & Pozrikidis (1998), theta, volume and energy balance
# (doc/capsule_shear_3d.md).
cellfront_script_test(capsule_shear_3d.rp1998 capsule_shear_3d.sh
  cellfront "3D capsule checks: OK")
# The 3D semi-implicit membrane force on a stiff capsule (Ca = 0.005): at
# four times the explicit step, D12 within 0.2% of the explicit force's; the
# same on two ranks (doc/numerics.md, "In 3D").
cellfront_script_test(capsule_shear_3d.semi_implicit
  semi_implicit_membrane_3d.sh cellfront "3D semi-implicit membrane checks: OK")
# The contact-resolved 3D onset against one level finer: the largest cluster
# force with 1 and 2 contact levels within 1.5%, converging at first order.
cellfront_script_test(detachment_3d.contact_zone_convergence
  contact_zone_convergence_3d.sh cellfront "contact zone convergence checks: OK")
# The bonds' springs in the 3D semi-implicit force on the coarse 3D onset:
# their explicit limit at a small step (the largest cluster force within 1%
# of the explicit bonds'), and at 5 us nearer the small step's than the
# explicit bonds'.
cellfront_script_test(detachment_3d.semi_implicit_bonds
  semi_implicit_bonds_3d.sh cellfront "3D semi-implicit bond checks: OK")
cellfront_script_test(capsule_shear.bp2000 bp2000_short.sh
  cellfront "B&P checks: OK")
# Areas of membrane and nucleus kept within 0.1% by the normal correction,
# which moves D by less than its discretization error.
cellfront_script_test(capsule_shear.area_conservation area_conservation.sh
  cellfront "area checks: OK")
# Detachment: bonds at the start, the trailing edge releases first, detached
# at 1.6 Pa but not at 0.4 Pa, from two short coarse runs.
# The matrix-free multigrid momentum and pressure preconditioners against
# AMG: the 2D (1 and 2 ranks) and 3D detachment onset scenes end in the same
# state to the solver tolerance (65 s on an idle machine).
cellfront_script_test(momentum_multigrid.onset momentum_multigrid.sh
  cellfront "matrix-free multigrid checks: OK")
set_tests_properties(momentum_multigrid.onset PROPERTIES PROCESSORS 2)
# Semi-implicit convection puts u into the momentum operator, which the
# matrix-free one does not have: refused before any work, naming both entries.
add_test(NAME momentum_multigrid.semi_implicit_refused
  COMMAND cellfront ${CMAKE_CURRENT_SOURCE_DIR}/momentum_multigrid/semi_implicit.prm)
set_tests_properties(momentum_multigrid.semi_implicit_refused PROPERTIES
  PASS_REGULAR_EXPRESSION "cellfront: error: flow solver/momentum preconditioner = 'matrix-free multigrid': .*flow solver/convection = 'semi-implicit'"
  FAIL_REGULAR_EXPRESSION "Cycle 0")
cellfront_script_test(detachment.shear_threshold detachment_shear.sh
  cellfront "detachment checks: OK")
# The default scene as calibrated (benchmarks/calibrate.sh): attached for
# 6 ms at 0.4 Pa, and at 1.0 Pa in a 9R channel detached within 10% of the
# paper's 6.0 ms, at its own resolution (about 70 CPU s).
cellfront_script_test(detachment.calibrated_default calibrated_default.sh
  cellfront "calibrated default checks: OK")
# The calibration re-derived by its one command from the runs kept in
# doc/data (no run: every set the optimizer asks for is cached): the same
# best set, objective and documented penalties (about 2 s).
cellfront_script_test(detachment.calibration_reproduces calibration_reproduces.sh
  cellfront "calibration reproduction checks: OK")

# Two capsules with nuclei in shear, point-symmetric about the box's centre:
# each other's images to the solver tolerance, volumes kept, and the same
# cells.csv on one rank and on two (the cells on different ranks).
cellfront_script_test(capsule_shear.cell_pair_3d cell_pair_3d.sh
  cellfront "cell pair checks: OK")

# Checkpoint and restart: killed with SIGKILL at a random step after a
# checkpoint and resumed, a run ends as the uninterrupted one (t_c, final
# norms, cells.csv), on one rank and on two, and on one rank with the
# matrix-free multigrid (its report identical to the last digit); a
# two-rank checkpoint resumed on one rank ends within the solver tolerance.
cellfront_script_test(checkpoint.restart checkpoint_restart.sh
  cellfront "checkpoint checks: OK")
cellfront_script_test(checkpoint.restart_3d checkpoint_restart_3d.sh
  cellfront "checkpoint checks: OK")
cellfront_script_test(checkpoint.restart_3d_semi_implicit
  checkpoint_restart_3d_semi_implicit.sh cellfront "checkpoint checks: OK")
# Checkpoints are flushed (fsync of every file and the folder before each
# rename, checked under strace when installed) and versioned: a state.bin
# of another format, not a checkpoint, or a scene with another dimension,
# markers, cells or adhesion is refused by --resume with what differs,
# before the checkpoint's mesh is read (about 15 s).
cellfront_script_test(checkpoint.format checkpoint_format.sh
  cellfront "checkpoint format checks: OK")
# A dying rank: rank 1 of two killed with SIGKILL mid-run; mpirun stops
# rank 0 within 10 s, both say so, and the last checkpoint resumes (about
# 20 CPU s).
cellfront_script_test(checkpoint.dying_rank dying_rank.sh
  cellfront "dying rank checks: OK")
set_tests_properties(checkpoint.dying_rank PROPERTIES TIMEOUT 300)

# After a failure that cannot be retried (a step ten times the membrane's
# stability limit, no retries) the last good state is the last accepted
# step: flow and fronts written, finite, not blown up.
cellfront_script_test(failure.last_good_state last_good_state.sh
  cellfront "last good checks: OK")

# A flow that grows without tangling a front (Eh = 25000 uN/m at 4 us):
# without the growth check it runs on to 47 times the inflow's velocity;
# with it the run stops, naming the growth, with a last good state within
# growth check/velocity factor times the scene's velocity scale.
cellfront_script_test(failure.growth_check growth_check.sh
  cellfront "growth checks: OK")

# A full disk (a small tmpfs, or a file size limit where mounting is not
# allowed) met by the fronts, the flow, the checkpoint's mesh and its
# state: the run stops with "cannot write 'FILE' (CAUSE)" and status 1,
# every file left is complete, and the last checkpoint resumes to the
# uninterrupted run's final state.
cellfront_script_test(failure.full_disk full_disk.sh
  cellfront "full disk checks: OK")

# The boundary-integral reference solver: exact limits (self-test), and its
# Hookean capsules at G = 0.125 and 0.4 against Breyiannis & Pozrikidis
# (2000) within the digitization error.
add_test(NAME capsule_bim.self_test COMMAND capsule_bim --self-test)
set_tests_properties(capsule_bim.self_test PROPERTIES
  PASS_REGULAR_EXPRESSION "capsule_bim self-test: OK")
cellfront_script_test(capsule_bim.bp2000 capsule_bim_bp2000.sh
  capsule_bim "BIM B&P checks: OK")

# The ensemble command (benchmarks/ensemble.py) on a tiny 2D detachment over
# four microvillus placements, two at once: killed with its runs and resumed
# (finished members kept, killed ones resumed from their checkpoints), one
# table row per member, and every statistic (t_c, first detachment, first
# rupture, half broken, contact at 0.1 ms, the attached fraction) equal to
# the one recomputed from the members' cells.csv.
cellfront_script_test(ensemble ensemble.sh cellfront "ensemble checks: OK")

# The robustness command (benchmarks/robustness.py) on the same tiny scene
# over two placements: a variant at the base's own value repeats the base bit
# for bit, every paired change in the table equals the one recomputed from
# the variants' members, a misspelt parameter is refused before anything
# runs, and a resumed finished study runs nothing.
cellfront_script_test(robustness robustness.sh cellfront "robustness checks: OK")

# benchmarks/wall_clearance.py: the lowest membrane vertex of a two-step 3D
# run lies on the flat contact face; a vertex made below the floor is found.
cellfront_script_test(wall_clearance wall_clearance.sh
  cellfront "wall clearance checks: OK")
