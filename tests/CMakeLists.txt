# Tests: correctness only (no wall-clock thresholds). Labels:
#   unit       element and engine unit tests
#   reference  case results against published or closed-form tables
#   input      malformed case files must give exit 2 and file:line:column
#   slow       long reference runs (CI runs them too: ctest -L slow)

add_executable(test_beam_element test_beam_element.c)
target_link_libraries(test_beam_element PRIVATE ancf)
add_test(NAME beam_element COMMAND test_beam_element)
set_tests_properties(beam_element PROPERTIES LABELS unit)

# The truss element (elements/truss.c): central differences, rigid motion,
# closed forms (tests/test_truss_element.c)
add_executable(test_truss_element test_truss_element.c)
target_link_libraries(test_truss_element PRIVATE ancf)
add_test(NAME truss_element COMMAND test_truss_element)
set_tests_properties(truss_element PROPERTIES LABELS unit)

add_executable(test_rigid_body test_rigid_body.c)
target_link_libraries(test_rigid_body PRIVATE ancf)
add_test(NAME rigid_body_element COMMAND test_rigid_body)
set_tests_properties(rigid_body_element PROPERTIES LABELS unit)

# The torque load and the force at a rigid body's point: virtual power
# against tau . w and F . v_P, dQ/dq against central differences, dead and
# follower (tests/test_loads.c)
add_executable(test_loads test_loads.c)
target_link_libraries(test_loads PRIVATE ancf)
add_test(NAME loads_torque_point_force COMMAND test_loads)
set_tests_properties(loads_torque_point_force PROPERTIES LABELS unit)

add_executable(test_assembly test_assembly.c)
target_link_libraries(test_assembly PRIVATE ancf)
add_test(NAME assembly_jacobian_semicircle
         COMMAND test_assembly ${PROJECT_SOURCE_DIR}/cases/paper/semicircle_beam.yaml)
set_tests_properties(assembly_jacobian_semicircle PROPERTIES LABELS unit)

# The inertia of saddle-point matrices with closed-form answers, by L D L^T
# (CHOLMOD) and by shift-invert (ARPACK): engine/linalg/inertia.h
add_executable(test_inertia test_inertia.c)
target_link_libraries(test_inertia PRIVATE ancf)
add_test(NAME inertia_known_counts COMMAND test_inertia)
set_tests_properties(inertia_known_counts PROPERTIES LABELS unit)

add_executable(test_linear_solvers test_linear_solvers.c)
target_link_libraries(test_linear_solvers PRIVATE ancf)
add_test(NAME linear_solvers_known_solution COMMAND test_linear_solvers)
set_tests_properties(linear_solvers_known_solution PROPERTIES LABELS unit)

# Reference comparisons (published tables and closed forms in tests/reference/)
set(ANCF $<TARGET_FILE:ancf_cli>)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
set(REF ${PROJECT_SOURCE_DIR}/tests/reference)
set(CASES ${PROJECT_SOURCE_DIR}/cases)

function(ancf_reference_test name case_file reference)
  add_test(NAME reference_${name}
           COMMAND ${ANCF} compare ${case_file} ${reference} -o ${OUT}/${name} ${ARGN})
  set_tests_properties(reference_${name} PROPERTIES LABELS reference)
endfunction()

ancf_reference_test(semicircle_beam_closed_form
  ${CASES}/paper/semicircle_beam.yaml ${REF}/semicircle_beam_closed_form.csv)
ancf_reference_test(semicircle_beam_extensible_40
  ${CASES}/paper/semicircle_beam.yaml ${REF}/semicircle_beam_extensible.csv
  --set bodies.0.elements=40)
ancf_reference_test(cantilever_tip_load
  ${CASES}/benchmarks/cantilever_tip_load.yaml ${REF}/cantilever_tip_load_closed_form.csv)

# A perturbed element must fail its comparison (exit 3 = out of tolerance):
# E scaled by 1.01 moves the cantilever's tip by 1%, ten times the tolerance.
add_test(NAME reference_cantilever_perturbed_E_fails
         COMMAND ${PROJECT_SOURCE_DIR}/tests/expect_exit.sh 3
                 ${ANCF} compare ${CASES}/benchmarks/cantilever_tip_load.yaml
                 ${REF}/cantilever_tip_load_closed_form.csv -o ${OUT}/cantilever_perturbed
                 --set materials.steel.E=1.01*E)
set_tests_properties(reference_cantilever_perturbed_E_fails PROPERTIES LABELS reference)
add_test(NAME reference_semicircle_perturbed_E_fails
         COMMAND ${PROJECT_SOURCE_DIR}/tests/expect_exit.sh 3
                 ${ANCF} compare ${CASES}/paper/semicircle_beam.yaml
                 ${REF}/semicircle_beam_extensible.csv -o ${OUT}/semicircle_perturbed
                 --set bodies.0.elements=40 --set materials.steel.E=1.01*E)
set_tests_properties(reference_semicircle_perturbed_E_fails PROPERTIES LABELS reference)
# Malformed reference tables: exit 2 at their file:line, never a PASS that
# compared nothing (no rows, no quantity, an infinite tolerance, a zero
# scale...); a byte order mark is read (tests/compare/NN_*.csv state the
# expected exit, line and message).
add_test(NAME compare_reference_tables
         COMMAND ${PROJECT_SOURCE_DIR}/tests/compare/run.sh ${ANCF}
                 ${PROJECT_SOURCE_DIR}/tests/compare
                 ${CASES}/benchmarks/cantilever_tip_load.yaml ${OUT}/compare_tables)
set_tests_properties(compare_reference_tables PROPERTIES LABELS input)

add_test(NAME convergence_semicircle_beam
         COMMAND ${PROJECT_SOURCE_DIR}/tests/convergence_semicircle.sh ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/convergence)
set_tests_properties(convergence_semicircle_beam PROPERTIES LABELS reference)

add_test(NAME static_summary_pays_for_what_it_uses
         COMMAND ${PROJECT_SOURCE_DIR}/tests/check_static_summary.sh ${ANCF}
                 ${CASES}/paper/semicircle_beam.yaml ${OUT}/summary_check)
set_tests_properties(static_summary_pays_for_what_it_uses PROPERTIES LABELS unit)

ancf_reference_test(cantilever_self_weight
  ${CASES}/benchmarks/cantilever_self_weight.yaml ${REF}/cantilever_self_weight_closed_form.csv)

add_test(NAME outputs_complete_and_readable
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_outputs.py ${ANCF}
                 ${CASES}/paper/semicircle_beam.yaml ${OUT}/outputs_check)
set_tests_properties(outputs_complete_and_readable PROPERTIES LABELS unit)

add_test(NAME static_solve_failure_keeps_results
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_solve_failure.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/solve_failure)
set_tests_properties(static_solve_failure_keeps_results PROPERTIES LABELS unit)

# Malformed case files: exit code 2, one line `file:line:column: what`, no
# crash or hang (tests/bad_input/NN_*.yaml state the expected position).
add_test(NAME bad_input_files
         COMMAND ${PROJECT_SOURCE_DIR}/tests/bad_input/run.sh ${ANCF}
                 ${PROJECT_SOURCE_DIR}/tests/bad_input)
set_tests_properties(bad_input_files PROPERTIES LABELS input)

add_executable(test_shell_element test_shell_element.c)
target_link_libraries(test_shell_element PRIVATE ancf)
add_test(NAME shell_element COMMAND test_shell_element)
set_tests_properties(shell_element PROPERTIES LABELS unit)
add_executable(test_shell_exact test_shell_exact.c)
target_link_libraries(test_shell_exact PRIVATE ancf)
add_test(NAME shell_exact COMMAND test_shell_exact)
add_executable(test_shell_coupling test_shell_coupling.c)
target_link_libraries(test_shell_coupling PRIVATE ancf)
add_test(NAME shell_coupling COMMAND test_shell_coupling)
set_tests_properties(shell_exact PROPERTIES LABELS unit)
add_test(NAME assembly_jacobian_shell_edge_moment
         COMMAND test_assembly ${PROJECT_SOURCE_DIR}/cases/paper/semicircle_shell.yaml
                 bodies.0.elements.0=6 bodies.0.elements.1=2)
set_tests_properties(assembly_jacobian_shell_edge_moment PROPERTIES LABELS unit)

# Shell reference comparisons
ancf_reference_test(strip_roll_up
  ${CASES}/benchmarks/strip_roll_up.yaml ${REF}/strip_roll_up_closed_form.csv)
ancf_reference_test(semicircle_shell_closed_form
  ${CASES}/paper/semicircle_shell.yaml ${REF}/semicircle_shell_closed_form.csv)
ancf_reference_test(liu2012_table1_plate_10x3
  ${CASES}/paper/parallelogram_plate_10x3.yaml ${REF}/liu2012_table1_plate_10x3.csv)
ancf_reference_test(liu2012_table1_plate_20x6
  ${CASES}/paper/parallelogram_plate_20x6.yaml ${REF}/liu2012_table1_plate_20x6.csv)
ancf_reference_test(liu2012_table1_plate_50x15
  ${CASES}/paper/parallelogram_plate_50x15.yaml ${REF}/liu2012_table1_plate_50x15.csv
  --set output.vtk=false)
set_tests_properties(reference_liu2012_table1_plate_50x15 PROPERTIES LABELS "reference;slow")
# Table 1 is held to its print precision (tolerances derived in the tables'
# headers): E x 1.001, which moves C by about 0.1%, must fail at 20x6 and
# 50x15 (exit 3)
add_test(NAME reference_liu2012_table1_plate_20x6_perturbed_E_fails
         COMMAND ${PROJECT_SOURCE_DIR}/tests/expect_exit.sh 3
                 ${ANCF} compare ${CASES}/paper/parallelogram_plate_20x6.yaml
                 ${REF}/liu2012_table1_plate_20x6.csv -o ${OUT}/plate_20x6_perturbed
                 --set materials.steel.E=1.001*E --set output.vtk=false)
set_tests_properties(reference_liu2012_table1_plate_20x6_perturbed_E_fails
                     PROPERTIES LABELS reference)
add_test(NAME reference_liu2012_table1_plate_50x15_perturbed_E_fails
         COMMAND ${PROJECT_SOURCE_DIR}/tests/expect_exit.sh 3
                 ${ANCF} compare ${CASES}/paper/parallelogram_plate_50x15.yaml
                 ${REF}/liu2012_table1_plate_50x15.csv -o ${OUT}/plate_50x15_perturbed
                 --set materials.steel.E=1.001*E --set output.vtk=false)
set_tests_properties(reference_liu2012_table1_plate_50x15_perturbed_E_fails
                     PROPERTIES LABELS "reference;slow")

# Pull-out of an open-ended cylinder (Sze et al. 2004 test 3.5; seed Sect. 6.3)
ancf_reference_test(sze2004_pullout_8x12
  ${CASES}/paper/pullout_cylinder_8x12.yaml ${REF}/sze2004_pullout_cylinder.csv
  --set output.vtk=false)
ancf_reference_test(sze2004_pullout_16x24
  ${CASES}/paper/pullout_cylinder_16x24.yaml ${REF}/sze2004_pullout_cylinder.csv
  --set output.vtk=false)
set_tests_properties(reference_sze2004_pullout_16x24 PROPERTIES LABELS "reference;slow")
ancf_reference_test(sze2004_pullout_24x36
  ${CASES}/paper/pullout_cylinder_24x36.yaml ${REF}/sze2004_pullout_cylinder.csv
  --set output.vtk=false)
set_tests_properties(reference_sze2004_pullout_24x36 PROPERTIES LABELS "reference;slow"
                     TIMEOUT 1200)
add_test(NAME outputs_complete_and_readable_shell
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_outputs.py ${ANCF}
                 ${CASES}/benchmarks/strip_roll_up.yaml ${OUT}/outputs_check_shell
                 --set output.vtk=true)
set_tests_properties(outputs_complete_and_readable_shell PROPERTIES LABELS unit)

# Dynamics: generalized-alpha order, GA vs IDA agreement, energy drift,
# constraint violation, joint-free scenes (tests/check_dynamics.py)
add_test(NAME dynamics_pendulum_checks
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_dynamics.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/dynamics)
set_tests_properties(dynamics_pendulum_checks PROPERTIES LABELS "unit;dynamics")

add_executable(test_constraints test_constraints.c)
target_link_libraries(test_constraints PRIVATE ancf)
add_test(NAME constraints_fd COMMAND test_constraints)
set_tests_properties(constraints_fd PROPERTIES LABELS unit)

# Every registry entry (constraints, loads, solvers, elements, force
# elements) has a name, the ops its kind requires, and a unique name
# (tests/test_registries.c)
add_executable(test_registries test_registries.c)
target_link_libraries(test_registries PRIVATE ancf)
add_test(NAME registries COMMAND test_registries)
set_tests_properties(registries PROPERTIES LABELS unit)

# Every force-element kind (engine/core/forces/): K and C against central
# differences at random states, Q = -dV/dx, rigid-motion invariance, the
# torques on their joints (tests/test_force_elements.c)
add_executable(test_force_elements test_force_elements.c)
target_link_libraries(test_force_elements PRIVATE ancf)
add_test(NAME force_elements_fd COMMAND test_force_elements)
set_tests_properties(force_elements_fd PROPERTIES LABELS unit)

# Contact with rigid primitives (engine/core/contact/): the gap functions'
# n and N, the law's dF/dy and dF/dyd, and whole contact elements' K and C
# (beam and shell against a plane, a sphere and a cylinder, fixed to ground
# or carried by a rigid body; penalty, damping, Coulomb and bristle
# friction) against central differences at random states; rigid-motion
# invariance (tests/test_contact.c)
add_executable(test_contact test_contact.c)
target_link_libraries(test_contact PRIVATE ancf)
add_test(NAME contact_jacobians COMMAND test_contact)
set_tests_properties(contact_jacobians PROPERTIES LABELS unit)

# Beam against beam contact (engine/core/contact/beam_pair.c,
# beam_contact.c): the projection's stationarity, the pair's K, C in modes
# 0, 1, 2 against central differences (re-projecting: the implicit-function
# Hessian), Q = -dV/dx, rigid motion, and the set's scatter through the
# assembly (crossed beams, a self-touching hairpin) against central
# differences of the residual (tests/test_beam_contact.c)
add_executable(test_beam_contact test_beam_contact.c)
target_link_libraries(test_beam_contact PRIVATE ancf)
add_test(NAME beam_contact_jacobians COMMAND test_beam_contact)
set_tests_properties(beam_contact_jacobians PROPERTIES LABELS unit)

# Double shell pendulum (seed Sect. 6.4): mesh sequence with generalized-
# alpha, 12x8 with IDA too (tests/check_double_pendulum.py)
add_test(NAME double_shell_pendulum_mesh_sequence
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_double_pendulum.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/double_pendulum)
set_tests_properties(double_shell_pendulum_mesh_sequence PROPERTIES
                     LABELS "dynamics;slow" TIMEOUT 1800)
# ... and 6x4 over 0.1 s in the Release pass: IDA (GGL, index 3) against
# generalized-alpha within the runs' own error estimates, generalized-
# alpha's energy balance at rho_inf = 1 (order 2 in h), IDA's energy change
# falling with rtol (tests/check_double_shell_pendulum.py)
add_test(NAME double_shell_pendulum_ida_vs_ga
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_double_shell_pendulum.py
                 ${ANCF} ${PROJECT_SOURCE_DIR} ${OUT}/double_shell_pendulum_6x4)
set_tests_properties(double_shell_pendulum_ida_vs_ga PROPERTIES
                     LABELS "dynamics;reference")

add_test(NAME sigint_ends_run_cleanly
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_sigint.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/sigint)
set_tests_properties(sigint_ends_run_cleanly PROPERTIES LABELS unit)

# The stiff and extreme suite (cases/extreme/, tests/check_extreme.py): each
# case runs its variants and prints the stability figures per run.
foreach(c inextensible_pendulum hinge_stiffness_ratio long_run_conservative
          thin_shell_roll_up shell_fold arc_bent_straight slack_cable arch_snap)
  add_test(NAME extreme_${c}
           COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_extreme.py ${ANCF}
                   ${PROJECT_SOURCE_DIR} ${OUT}/extreme_${c} ${c})
  set_tests_properties(extreme_${c} PROPERTIES LABELS extreme TIMEOUT 1200)
endforeach()
# the two that take about a minute each (Release)
set_tests_properties(extreme_inextensible_pendulum extreme_long_run_conservative
                     PROPERTIES LABELS "extreme;slow")
# Checkpoint/restart: generalized-alpha bit for bit, IDA within its
# tolerance, backup fallback, refused mismatch (tests/check_restart.py)
add_test(NAME restart_continues_dynamic_run
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_restart.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/restart)
set_tests_properties(restart_continues_dynamic_run PROPERTIES LABELS "unit;dynamics")

# A dynamic run that cannot go on: exit 1, message with t and what to try,
# every converged step in probes.csv/summary.json (tests/check_dynamic_failure.py)
add_test(NAME dynamic_solve_failure_keeps_results
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_dynamic_failure.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/dynamic_failure)
set_tests_properties(dynamic_solve_failure_keeps_results PROPERTIES LABELS "unit;dynamics")

# A NaN from an element: the assembly names it, a run stops cleanly
add_executable(test_nonfinite test_nonfinite.c)
target_link_libraries(test_nonfinite PRIVATE ancf)
add_test(NAME nonfinite_element_stops_run
         COMMAND test_nonfinite ${CASES}/benchmarks/flexible_pendulum.yaml ${OUT}/nonfinite)
set_tests_properties(nonfinite_element_stops_run PROPERTIES LABELS "unit;dynamics")

# Continuation (solver.control: arc_length, docs/continuation.md).
# Pull-out cylinder through its snap (Sze et al. 2004 test 3.5): the stable
# branches against the reference (first crossing of each load level), and
# the path through the band 0.50-0.525 followed, with the load going down
# (tests/check_arc_length_path.py); the same check on the load-controlled
# run must fail (it jumps).
ancf_reference_test(sze2004_pullout_8x12_arc_length
  ${CASES}/paper/pullout_cylinder_16x24_arc_length.yaml
  ${REF}/sze2004_pullout_cylinder_arc_length.csv
  --set parameters.n_circ=12 --set parameters.n_axial=8)
set_tests_properties(reference_sze2004_pullout_8x12_arc_length PROPERTIES
                     FIXTURES_SETUP pullout_arc_8x12)
add_test(NAME pullout_8x12_arc_length_follows_snap
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_arc_length_path.py
                 ${OUT}/sze2004_pullout_8x12_arc_length/probes.csv -B.ux 0.50 0.525 0.1 4)
set_tests_properties(pullout_8x12_arc_length_follows_snap PROPERTIES
                     LABELS reference FIXTURES_REQUIRED pullout_arc_8x12)
set_tests_properties(reference_sze2004_pullout_8x12 PROPERTIES
                     FIXTURES_SETUP pullout_load_8x12)
add_test(NAME pullout_8x12_load_control_jumps_snap
         COMMAND ${PROJECT_SOURCE_DIR}/tests/expect_exit.sh 1 python3
                 ${PROJECT_SOURCE_DIR}/tests/check_arc_length_path.py
                 ${OUT}/sze2004_pullout_8x12/probes.csv -B.ux 0.50 0.525 0.1 4)
set_tests_properties(pullout_8x12_load_control_jumps_snap PROPERTIES
                     LABELS reference FIXTURES_REQUIRED pullout_load_8x12)
ancf_reference_test(sze2004_pullout_16x24_arc_length
  ${CASES}/paper/pullout_cylinder_16x24_arc_length.yaml
  ${REF}/sze2004_pullout_cylinder_arc_length.csv)
set_tests_properties(reference_sze2004_pullout_16x24_arc_length PROPERTIES
                     LABELS "reference;slow" FIXTURES_SETUP pullout_arc_16x24)
add_test(NAME pullout_16x24_arc_length_follows_snap
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_arc_length_path.py
                 ${OUT}/sze2004_pullout_16x24_arc_length/probes.csv -B.ux 0.50 0.525 0.1 4)
set_tests_properties(pullout_16x24_arc_length_follows_snap PROPERTIES
                     LABELS "reference;slow" FIXTURES_REQUIRED pullout_arc_16x24)
# Stability of static equilibria (solver.inertia, stability.require_stable;
# tests/check_stability.py): a pinned pendulum upright (2 negative
# eigenvalues on the joint's manifold, 1 in a plane) and hanging (0), exit
# 3 with require_stable; Euler's column (the count 0 -> 2 at pi^2 EI/4L^2);
# the snapping roof's count 0 -> 1 -> 0 at the load's extrema along the
# arc-length path; a follower load's unsymmetric tangent by shift-invert.
foreach(which pendulum column roof follower)
  add_test(NAME stability_static_${which}
           COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_stability.py ${ANCF}
                   ${PROJECT_SOURCE_DIR} ${OUT}/stability_${which} ${which})
  set_tests_properties(stability_static_${which} PROPERTIES LABELS reference)
endforeach()
# Snapping hinged cylindrical roof (Sze et al. 2004 test 3.8, h = 12.7): the
# load factor at the tabulated centre deflections, through both limit
# points; E x 1.05 must fail (exit 3: out of tolerance).
ancf_reference_test(sze2004_hinged_roof
  ${CASES}/benchmarks/snapping_roof.yaml ${REF}/sze2004_hinged_roof_h12.7.csv)
add_test(NAME reference_sze2004_hinged_roof_perturbed_E_fails
         COMMAND ${PROJECT_SOURCE_DIR}/tests/expect_exit.sh 3 ${ANCF} compare
                 ${CASES}/benchmarks/snapping_roof.yaml ${REF}/sze2004_hinged_roof_h12.7.csv
                 -o ${OUT}/hinged_roof_perturbed_E --set materials.mat.E=1.05*E
                 --set solver.end_load_factor=1.2)
set_tests_properties(reference_sze2004_hinged_roof_perturbed_E_fails PROPERTIES LABELS reference)
# The thinner roof, h = 6.35: snap-through and snap-back (the deflection
# turns back too), compared by distance to the computed path
# (tests/check_path_distance.py); E x 1.05 must fail.
add_test(NAME hinged_roof_h6.35_run
         COMMAND ${ANCF} run ${CASES}/benchmarks/snapping_roof.yaml -o ${OUT}/hinged_roof_h6.35
                 --quiet --set parameters.h=6.35)
set_tests_properties(hinged_roof_h6.35_run PROPERTIES LABELS reference
                     FIXTURES_SETUP hinged_roof_thin)
add_test(NAME reference_sze2004_hinged_roof_h6.35_snap_back
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_path_distance.py
                 ${OUT}/hinged_roof_h6.35/probes.csv ${REF}/sze2004_hinged_roof_h6.35.csv 0.01)
set_tests_properties(reference_sze2004_hinged_roof_h6.35_snap_back PROPERTIES
                     LABELS reference FIXTURES_REQUIRED hinged_roof_thin)
add_test(NAME hinged_roof_h6.35_perturbed_E_run
         COMMAND ${ANCF} run ${CASES}/benchmarks/snapping_roof.yaml -o ${OUT}/hinged_roof_h6.35_E
                 --quiet --set parameters.h=6.35 --set materials.mat.E=1.05*E)
set_tests_properties(hinged_roof_h6.35_perturbed_E_run PROPERTIES LABELS reference
                     FIXTURES_SETUP hinged_roof_thin_E)
add_test(NAME reference_sze2004_hinged_roof_h6.35_perturbed_E_fails
         COMMAND ${PROJECT_SOURCE_DIR}/tests/expect_exit.sh 1 python3
                 ${PROJECT_SOURCE_DIR}/tests/check_path_distance.py
                 ${OUT}/hinged_roof_h6.35_E/probes.csv ${REF}/sze2004_hinged_roof_h6.35.csv 0.01)
set_tests_properties(reference_sze2004_hinged_roof_h6.35_perturbed_E_fails PROPERTIES
                     LABELS reference FIXTURES_REQUIRED hinged_roof_thin_E)
add_test(NAME outputs_complete_and_readable_arc_length
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_outputs.py ${ANCF}
                 ${CASES}/benchmarks/snapping_roof.yaml ${OUT}/outputs_check_arc_length
                 --set output.vtk=true --set parameters.n_circ=4 --set parameters.n_axial=4)
set_tests_properties(outputs_complete_and_readable_arc_length PROPERTIES LABELS unit)
# Arc length on load-controlled reference cases must reproduce their
# tables: the strip rolled up by an edge moment (a follower load, large
# rotations: without the corrector's divergence guard it converged to a
# spurious equilibrium, 20x the tolerance off), the parallelogram plate and
# the semicircular beam.
ancf_reference_test(strip_roll_up_arc_length
  ${CASES}/benchmarks/strip_roll_up.yaml ${REF}/strip_roll_up_closed_form.csv
  --set solver.control=arc_length)
ancf_reference_test(liu2012_table1_plate_10x3_arc_length
  ${CASES}/paper/parallelogram_plate_10x3.yaml ${REF}/liu2012_table1_plate_10x3.csv
  --set solver.control=arc_length --set output.vtk=false)
ancf_reference_test(semicircle_beam_closed_form_arc_length
  ${CASES}/paper/semicircle_beam.yaml ${REF}/semicircle_beam_closed_form.csv
  --set solver.control=arc_length)

# solver.jacobian: finite_difference (engine/assembly.c): its assembled
# Jacobian against a global difference quotient of the residual (beam and
# shell), and the same generalized-alpha answer as the analytic Jacobian
# within the Newton-tolerance bound derived in tests/check_jacobian_options.py
add_test(NAME assembly_jacobian_fd_option_semicircle
         COMMAND test_assembly ${PROJECT_SOURCE_DIR}/cases/paper/semicircle_beam.yaml
                 solver.jacobian=finite_difference)
add_test(NAME assembly_jacobian_fd_option_plate
         COMMAND test_assembly ${PROJECT_SOURCE_DIR}/cases/paper/parallelogram_plate_10x3.yaml
                 solver.jacobian=finite_difference)
add_test(NAME jacobian_options_same_answer
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_jacobian_options.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/jacobian_options)
add_test(NAME linear_solvers_same_answer
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_linear_solvers.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/linear_solvers)
set_tests_properties(assembly_jacobian_fd_option_semicircle
                     assembly_jacobian_fd_option_plate
                     jacobian_options_same_answer
                     linear_solvers_same_answer PROPERTIES LABELS unit)

# The include graph follows the layers of docs/architecture.md (no include
# up a layer, none sideways between folders of a layer, no cycle); the
# self-test adds a back edge and must see it.
add_test(NAME include_layers
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_layers.py
                 ${PROJECT_SOURCE_DIR} --self-test)
set_tests_properties(include_layers PROPERTIES LABELS unit)

# Every exit code of `ancf` provoked, and the tables of --help and
# README.md agree (tests/check_exit_codes.py; out of memory is skipped in
# the sanitizer build, whose shadow memory exceeds the ulimit by itself)
if(ANCF_SANITIZE)
  set(ANCF_EXIT_CODE_FLAGS --sanitized)
endif()
add_test(NAME exit_codes
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_exit_codes.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/exit_codes ${ANCF_EXIT_CODE_FLAGS})
set_tests_properties(exit_codes PROPERTIES LABELS "unit;input")

# A joint nonlinear in the coordinates (distance link) in generalized-alpha
# and IDA: constraint, energy, and agreement within the estimated errors
# (tests/check_nonlinear_joints.py)
add_test(NAME dynamics_nonlinear_joint
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_nonlinear_joints.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/nonlinear_joint)
set_tests_properties(dynamics_nonlinear_joint PROPERTIES LABELS "unit;dynamics")

# Joints in statics: the propped cantilever against its closed form (mid-
# span deflection), its reaction, the issue's pinned-tip reproducer and a
# prescribed tip lift (tests/check_propped_cantilever.py)
ancf_reference_test(propped_cantilever
  ${CASES}/benchmarks/propped_cantilever.yaml ${REF}/propped_cantilever_closed_form.csv)
add_test(NAME static_joints_reactions
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_propped_cantilever.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/static_joints)
set_tests_properties(static_joints_reactions PROPERTIES LABELS "unit;reference")

# The truss element in a run: the von Mises truss (two bars, apex load)
# through both limit points by arc length against its closed form P(w)
# (tests/reference/von_mises_truss_closed_form.csv; E x 1.05 must fail),
# every increment to 1e-9 Pmax, nodes of 3 coordinates, its VTU cells
# (tests/check_truss.py)
ancf_reference_test(von_mises_truss
  ${CASES}/benchmarks/von_mises_truss.yaml ${REF}/von_mises_truss_closed_form.csv)
add_test(NAME reference_von_mises_truss_perturbed_E_fails
         COMMAND ${PROJECT_SOURCE_DIR}/tests/expect_exit.sh 3 ${ANCF} compare
                 ${CASES}/benchmarks/von_mises_truss.yaml
                 ${REF}/von_mises_truss_closed_form.csv
                 -o ${OUT}/von_mises_truss_perturbed_E
                 --set materials.steel.E=1.05*E)
set_tests_properties(reference_von_mises_truss_perturbed_E_fails PROPERTIES
                     LABELS reference)
add_test(NAME truss_von_mises_closed_form
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_truss.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/truss)
set_tests_properties(truss_von_mises_closed_form PROPERTIES
                     LABELS "unit;reference")

# Rigid bodies and mechanism joints in dynamics: the rigid double pendulum
# (revolute joints) and the motor-driven rigid slider-crank against
# minimal-coordinate references (tests/rigid_mechanisms_reference.py),
# energy, joint forces, IDA against generalized-alpha
# (tests/check_rigid_mechanisms.py)
add_test(NAME rigid_mechanisms
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_rigid_mechanisms.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/rigid_mechanisms)
set_tests_properties(rigid_mechanisms PROPERTIES LABELS "reference;dynamics")

# Force elements (engine/core/forces/): the translational spring-damper
# against the damped oscillator's closed form in generalized-alpha and IDA,
# its probe's power against the kinetic energy, and a hanging mass in
# statics (tests/check_force_elements.py)
add_test(NAME force_elements
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_force_elements.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/force_elements)
set_tests_properties(force_elements PROPERTIES LABELS "reference;dynamics")

# Contact with rigid primitives (engine/core/contact/): a rod sliding on an
# incline (acceleration, energy balance with the friction work, at three
# length scales; sticking below the friction angle) and the capstan (T2/T1
# = exp(mu theta), the line load T/R) against closed forms
# (tests/check_contact.py)
add_test(NAME contact_primitives
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_contact.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/contact_primitives)
set_tests_properties(contact_primitives PROPERTIES LABELS "reference;dynamics")

# Beam against beam contact (engine/core/contact/beam_contact.c): crossed
# cantilevers against the series-spring closed form (point contact), a rod
# rolled past one turn onto itself (self-contact, line contact, end
# points): no part of its axis closer to another than 2 R less the law's
# penetration (tests/check_beam_contact.py)
add_test(NAME beam_contact
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_beam_contact.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/beam_contact)
set_tests_properties(beam_contact PROPERTIES LABELS "reference;slow")

# The explicit Runge-Kutta method (engine/solvers/explicit_rk.c) on the
# rigid double pendulum against its minimal-coordinate reference: order 3,
# joints held by the projection, adaptive runs within their local
# tolerances, restarts bit for bit (tests/check_explicit_rk.py)
add_test(NAME explicit_rk
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_explicit_rk.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/explicit_rk)
set_tests_properties(explicit_rk PROPERTIES LABELS "reference;dynamics")

# Adaptive generalized-alpha on the rigid double pendulum and the flexible
# slider-crank against their references: within the sum of their local
# tolerances, tolerance proportionality (tests/check_adaptive.py)
add_test(NAME adaptive_generalized_alpha
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_adaptive.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/adaptive)
set_tests_properties(adaptive_generalized_alpha PROPERTIES LABELS "reference;dynamics")

# solver.threads: the element loops on 1, 2, 3 threads give the same bits
# (dynamics of shells and jointed beams, statics); summary.json's BLAS
# (tests/check_threads.py)
add_test(NAME threads_same_bits
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_threads.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/threads)
set_tests_properties(threads_same_bits PROPERTIES LABELS "unit;dynamics")

# The slider-crank with a flexible ANCF rod (Ellenbroek & Schilder 2018):
# mesh and step convergence, the rigid limit against the rigid references,
# IDA (ggl, index3) against generalized-alpha within their estimated
# errors (tests/check_flexible_slider_crank.py)
add_test(NAME flexible_slider_crank
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_flexible_slider_crank.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/flexible_slider_crank)
set_tests_properties(flexible_slider_crank PROPERTIES LABELS "reference;dynamics")

# The spin-up beam of Simo & Vu-Quoc (1986) on a motor-driven hub: mesh and
# step convergence, bounded after the spin-up, the centrifugal stretch
# against the rotating bar's closed form, the tip history against an
# independent geometrically exact rod (tests/reference/spinup_beam_ws6.csv)
# within its error plus ours (tests/check_spin_up_beam.py)
add_test(NAME spin_up_beam
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_spin_up_beam.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/spin_up_beam)
set_tests_properties(spin_up_beam PROPERTIES LABELS "reference;dynamics")

# Welds (beam to a hub, a shell edge to a block, the direction clamp), a
# revolute joint and a motor in statics against closed forms
# (tests/check_welds.py)
add_test(NAME welds_static
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_welds.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/welds)
set_tests_properties(welds_static PROPERTIES LABELS "unit;reference")

# Joint axes at any finite scale (revolute, motor, prismatic: [0, 1e300, 0]
# runs as [0, 1, 0]), and a static solve of a rigid mechanism explains the
# free rotation, not a beam's torsion (tests/check_joint_axes_rigid_static.py)
add_test(NAME joint_axes_and_rigid_static_hint
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_joint_axes_rigid_static.py
                 ${ANCF} ${OUT}/joint_axes)
set_tests_properties(joint_axes_and_rigid_static_hint PROPERTIES LABELS "unit")

# Dynamic runs that start from a static solve (initial_state: static): a
# sagged cable released stays at rest, a pre-bent cantilever swings at its
# first bending frequency; initial velocities the joints do not allow are
# refused naming the joint (tests/check_initial_state.py)
add_test(NAME initial_state_from_statics
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_initial_state.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/initial_state)
set_tests_properties(initial_state_from_statics PROPERTIES LABELS "reference;dynamics")

# No silent data loss: runs that lose or falsify results must not report
# success (tests/check_no_silent_loss.py: write errors, signals, locks,
# restarts, names and paths, sizes)
add_test(NAME no_silent_loss
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_no_silent_loss.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/no_silent_loss)
set_tests_properties(no_silent_loss PROPERTIES LABELS "unit;input")

# The installed tree used from outside (cmake --install into a temporary
# prefix; the header alone, the CLI, examples/step_pendulum.c built with
# pkg-config and with find_package(ancf), shared and static): docs/c-api.md
add_test(NAME install_tree_usable
         COMMAND ${PROJECT_SOURCE_DIR}/tests/check_install.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${ANCF_SANITIZE})
set_tests_properties(install_tree_usable PROPERTIES LABELS unit)

# The Python package (python/ancf through cffi on libancf.so, docs/python.md):
# python/tests/test_*.py with Debian's python3 (not a python3 on PATH).
# Skipped (77) if it lacks numpy, cffi or pytest (tools/install-deps.sh) or
# in a sanitizer build (an ASan library cannot be loaded into python3).
add_test(NAME python
         COMMAND sh -c "if [ '$<BOOL:${ANCF_SANITIZE}>' = 1 ]; then echo 'skipped: ASan build'; exit 77; fi; /usr/bin/python3 -c 'import numpy, cffi, pytest' || { echo 'skipped: /usr/bin/python3 lacks numpy, cffi or pytest'; exit 77; }; exec /usr/bin/python3 -m pytest -q -p no:cacheprovider python/tests"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python PROPERTIES LABELS unit SKIP_RETURN_CODE 77
  ENVIRONMENT "ANCF_LIBRARY=$<TARGET_FILE:ancf>;PYTHONDONTWRITEBYTECODE=1")

# The stepping C API of include/ancf/ancf.h (tests/test_sim_api.c):
# stepping equals running, a user force equals a load, threads, bad input
add_executable(test_sim_api test_sim_api.c)
target_link_libraries(test_sim_api PRIVATE ancf Threads::Threads)
add_test(NAME sim_api COMMAND test_sim_api ${PROJECT_SOURCE_DIR} ${OUT}/sim_api)
set_tests_properties(sim_api PROPERTIES LABELS unit)
# The stepping C API used the wrong way (tests/test_sim_misuse.c): a
# callback calling back into its own sim, stepping after a failed init, a
# user force that fails or gives NaN, summary.json of a run that failed
# before its solver started
add_executable(test_sim_misuse test_sim_misuse.c)
target_link_libraries(test_sim_misuse PRIVATE ancf)
add_test(NAME sim_misuse COMMAND test_sim_misuse ${PROJECT_SOURCE_DIR}
         ${OUT}/sim_misuse)
set_tests_properties(sim_misuse PROPERTIES LABELS unit TIMEOUT 300)

# The time-stepping driver (engine/solvers/stepper.h, tests/test_stepper.c):
# generalized-alpha's local error estimate against the true local error of
# a closed-form motion, events (terminal and not) in generalized-alpha and
# IDA against a closed-form crossing time
add_executable(test_stepper test_stepper.c)
target_link_libraries(test_stepper PRIVATE ancf)
add_test(NAME stepper_closed_form COMMAND test_stepper)
set_tests_properties(stepper_closed_form PROPERTIES LABELS "unit;dynamics")

# The element op strains() (elements/element.h): Int density = energy(),
# closed forms, rigid-motion invariance (tests/test_element_strains.c)
add_executable(test_element_strains test_element_strains.c)
target_link_libraries(test_element_strains PRIVATE ancf)
add_test(NAME element_strains COMMAND test_element_strains)
set_tests_properties(element_strains PROPERTIES LABELS unit)

# The VTU output read by meshio and VTK (Debian's python3-meshio and
# python3-vtk9, with Debian's python3): cells and fields, binary = ASCII,
# shells as surfaces, velocities, no stale files (tests/check_vtk_output.py)
add_test(NAME vtk_output
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/check_vtk_output.py
                 ${ANCF} ${PROJECT_SOURCE_DIR} ${OUT}/vtk_output)
set_tests_properties(vtk_output PROPERTIES LABELS unit SKIP_RETURN_CODE 77)

# Probe kinds: tangents against the closed-circle closed form and d r/d xi,
# shell normals (radial at t = 0), a pin's reaction = the load, bad input
# (tests/check_probe_kinds.py)
add_test(NAME probe_kinds
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_probe_kinds.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/probe_kinds)
set_tests_properties(probe_kinds PROPERTIES LABELS "unit;reference")

# solver.type: modal (ARPACK shift-invert): cantilever and free-free beam
# against Euler-Bernoulli at two meshes (order-4 convergence, Richardson),
# a prestressed string about its static state, generalized-alpha's free
# vibration period, bad input (tests/check_modal.py)
add_test(NAME modal
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_modal.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/modal)
set_tests_properties(modal PROPERTIES LABELS modal)

# `ancf bench` on the flexible pendulum (0.2 s): every solver's sweep in
# bench.csv, generalized-alpha's error of order 2 in h, the plot's error
# definition, ticks and labels (tests/check_bench.py)
add_test(NAME bench_work_precision
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_bench.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/bench)
set_tests_properties(bench_work_precision PROPERTIES LABELS "unit;dynamics")

# ancf bench's errors on the rigid double pendulum against its exact motion:
# with the case's reference table, and with the bench's own reference
# (within a factor 2; tests/check_bench_reference.py)
add_test(NAME bench_errors_true
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_bench_reference.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/bench_reference)
set_tests_properties(bench_errors_true PROPERTIES LABELS "reference;dynamics")

# bending: exact against Reissner's extensible elastica (shooting, RK4): a
# cantilever under a dead tip load, EA L^2/EI = 1e3, 16/32/64 elements;
# bending: paper's mesh-independent difference (tests/check_extensible_elastica.py)
add_test(NAME reference_extensible_elastica
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_extensible_elastica.py
                 ${ANCF} ${PROJECT_SOURCE_DIR} ${OUT}/extensible_elastica)
set_tests_properties(reference_extensible_elastica PROPERTIES LABELS reference)

# The shell's bending: exact against the closed-form ring of the strip of
# Sze et al. 2004 test 3.2, 4x1 to 32x8, observed order >= 2, and bending:
# paper beside it at the Kirchhoff-Love strip's own limit
# (tests/check_shell_strip_convergence.py)
add_test(NAME reference_shell_strip_convergence
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_shell_strip_convergence.py
                 ${ANCF} ${PROJECT_SOURCE_DIR} ${OUT}/shell_strip_convergence)
set_tests_properties(reference_shell_strip_convergence PROPERTIES LABELS reference)
# The edge coupling on a skewed mesh: the Table 1 plate with bending: exact
# converges to the ABAQUS S4R value at order >= 2
# (tests/check_shell_skewed_convergence.py)
add_test(NAME reference_shell_skewed_convergence
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_shell_skewed_convergence.py
                 ${ANCF} ${PROJECT_SOURCE_DIR} ${OUT}/shell_skewed_convergence)
set_tests_properties(reference_shell_skewed_convergence PROPERTIES LABELS reference)

# The torque load and point_force at a material point against closed forms:
# the torque-driven pendulum (angular acceleration, work-energy over a turn,
# follower = dead, in generalized-alpha and IDA), a tip force following the
# rod, a cantilever under a force inside an element (tests/check_torque_loads.py)
add_test(NAME torque_point_loads
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/check_torque_loads.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/torque_point_loads)
set_tests_properties(torque_point_loads PROPERTIES LABELS "reference;dynamics")

# Force elements on rotations (engine/core/forces/): a torsional pendulum
# on a rotational spring-damper (period, log decrement; generalized-alpha
# and IDA), a flywheel spun up by a DC torque motor, coupled 6 x 6 bushings
# in statics, against closed forms (tests/check_rotational_forces.py)
add_test(NAME rotational_force_elements
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/check_rotational_forces.py
                 ${ANCF} ${PROJECT_SOURCE_DIR} ${OUT}/rotational_forces)
set_tests_properties(rotational_force_elements PROPERTIES LABELS "reference;dynamics")

# Impacts and indentation with the penalty contact (engine/core/contact/):
# a rod and a closed ring bouncing on the ground (energy over the bounces
# within the generalized-alpha step-error estimate, the rod's contact time
# and penetration against the energy integral, damped rest against a
# static run and w/k + onset/2, GA against IDA) and a sphere pressed into a
# clamped plate (Timoshenko's point-load deflection, contact force = load)
# (tests/check_contact_dynamics.py); the slow one adds h/4 and a mesh
# sequence of the plate
add_test(NAME contact_dynamics
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_contact_dynamics.py
                 ${ANCF} ${PROJECT_SOURCE_DIR} ${OUT}/contact_dynamics)
set_tests_properties(contact_dynamics PROPERTIES LABELS "reference;dynamics")
add_test(NAME contact_dynamics_slow
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_contact_dynamics.py
                 ${ANCF} ${PROJECT_SOURCE_DIR} ${OUT}/contact_dynamics_slow
                 --slow)
set_tests_properties(contact_dynamics_slow PROPERTIES
                     LABELS "reference;dynamics;slow")

# A flat-belt drive: two pulleys, a closed pre-tensioned ANCF belt with
# friction, a motor and a viscous brake (cases/contact/belt_drive.yaml):
# transmitted torque, Euler-Eytelwein along the slip arc, force balance of
# the wraps and the tensioner, GA against IDA (tests/check_belt_drive.py)
add_test(NAME belt_drive
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_belt_drive.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/belt_drive)
set_tests_properties(belt_drive PROPERTIES LABELS "reference;dynamics")

# The loader's one place for solver capabilities (tests/test_capabilities.c,
# engine/case/case_capability.c), and that no other loader file decides one
# (tests/check_capabilities.py)
add_executable(test_capabilities test_capabilities.c)
target_link_libraries(test_capabilities PRIVATE ancf)
add_test(NAME capabilities COMMAND test_capabilities)
add_test(NAME capabilities_one_place
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_capabilities.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(capabilities capabilities_one_place PROPERTIES LABELS "unit")

# Every registry name in docs/case-format.md's Kinds table and in its
# sections; no split table; messages list the registries' names
# (tests/check_docs_kinds.py)
add_test(NAME docs_kinds
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_docs_kinds.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} --self-test)
set_tests_properties(docs_kinds PROPERTIES LABELS "unit")

# Campaigns (`ancf sweep`, python/ancf/campaign.py, docs/campaigns.md): the
# 40-run semicircle study with --jobs 1 and 2 (the same bits), killed and
# restarted, stopped by SIGTERM, 3 failing runs of 10, bad campaign files at
# their line:column (tests/check_campaign.py); `ancf bench --jobs 2` gives
# the errors of --jobs 1 (tests/check_bench_jobs.py). Debian's python3 runs
# the runner (ctest's python3 may be another); skipped (77) without numpy,
# cffi or yaml, and in sanitizer builds (the runner imports the package,
# which loads libancf.so: an ASan library cannot be loaded into python3).
foreach(check campaign bench_jobs)
  add_test(NAME ${check}
           COMMAND sh -c "if [ '$<BOOL:${ANCF_SANITIZE}>' = 1 ]; then echo 'skipped: ASan build'; exit 77; fi; exec /usr/bin/python3 \"$0\" \"$@\""
                   ${PROJECT_SOURCE_DIR}/tests/check_${check}.py ${ANCF}
                   ${PROJECT_SOURCE_DIR} ${OUT}/${check})
  set_tests_properties(${check} PROPERTIES LABELS "unit;campaign"
    SKIP_RETURN_CODE 77 TIMEOUT 600
    ENVIRONMENT "ANCF_LIBRARY=$<TARGET_FILE:ancf>;PYTHONDONTWRITEBYTECODE=1")
endforeach()

# Campaigns through a real Dask scheduler and two workers that the test
# starts on 127.0.0.1 and stops by their PIDs (tests/check_campaign_dask.py):
# the 40-run study equal to --jobs 1 bit for bit, ancf.sweep with a
# distributed.Client, an unreachable scheduler (exit 4, nothing lost).
add_test(NAME campaign_dask
         COMMAND sh -c "if [ '$<BOOL:${ANCF_SANITIZE}>' = 1 ]; then echo 'skipped: ASan build'; exit 77; fi; exec /usr/bin/python3 \"$0\" \"$@\""
                 ${PROJECT_SOURCE_DIR}/tests/check_campaign_dask.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/campaign_dask)
set_tests_properties(campaign_dask PROPERTIES LABELS "campaign;dask"
  SKIP_RETURN_CODE 77 TIMEOUT 900
  ENVIRONMENT "ANCF_LIBRARY=$<TARGET_FILE:ancf>;PYTHONDONTWRITEBYTECODE=1")

# Campaigns through a real single-node Slurm (slurm-wlm and munge): the test
# starts munged, slurmctld and slurmd on this host (a fresh state folder,
# free ports, no cgroups), runs a 10-run study as a job array of 4 tasks
# (ancf sweep --slurm --chunk 3), stops the daemons by their PIDs and
# removes the folder (tests/check_campaign_slurm.py). Skipped (77) when not
# root or the packages are missing (tools/install-deps.sh --test).
add_test(NAME campaign_slurm
         COMMAND sh -c "if [ '$<BOOL:${ANCF_SANITIZE}>' = 1 ]; then echo 'skipped: ASan build'; exit 77; fi; exec /usr/bin/python3 \"$0\" \"$@\""
                 ${PROJECT_SOURCE_DIR}/tests/check_campaign_slurm.py ${ANCF}
                 ${PROJECT_SOURCE_DIR} ${OUT}/campaign_slurm)
set_tests_properties(campaign_slurm PROPERTIES LABELS "campaign;slurm"
  SKIP_RETURN_CODE 77 TIMEOUT 900
  ENVIRONMENT "ANCF_LIBRARY=$<TARGET_FILE:ancf>;PYTHONDONTWRITEBYTECODE=1")
