## Scenes: .prm files run by the program itself in its deterministic test
## mode (TEST_TARGET); stdout is compared with the .output file, whose
## derivation is written in the .prm.  The run's table is then checked by
## check_run.py (equilibrium, ties, symmetry, convergence rate) and two
## load paths are compared by compare_runs.py.
##
## A scene with a NAME.mpirun=2.output runs on 2 MPI ranks too (deal.II's
## convention): its stdout in test mode does not depend on the rank count,
## so that file is the 1-rank .output, and compare_runs.py checks the two
## tables to solver tolerance.
##
## A test that reads a scene's run requires that scene's fixture, so that
## any `ctest -R` subset runs what it reads (tests/check_fixtures.py checks
## this for every test).  A fixture is appended to the scene's test, never
## set: set_tests_properties would replace one that another block gave it.
# OpenMPI refuses root (CI) and more ranks than cores without these
set(DEAL_II_MPIEXEC_PREFLAGS --allow-run-as-root --oversubscribe)
deal_ii_pickup_tests()

set(_scene_dir ${CMAKE_CURRENT_BINARY_DIR})
set(_src ${CMAKE_CURRENT_SOURCE_DIR})

function(suture_scene_run_dir var name)
  set(${var} ${_scene_dir}/${name}.${SUTURE_BUILD_SUFFIX}/runs/${name} PARENT_SCOPE)
endfunction()

foreach(_scene v_wound_reference v_wound_simultaneous v_wound_bite
    v_wound_half_closed v_wound_adaptive refinement_study)
  set_property(TEST scenes/${_scene}.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_${_scene})
endforeach()

# Equilibrium and ties after every increment of a converged run: the support
# reactions sum to zero (the stitches are internal forces), each stitch's
# forces on the two flanks cancel, closed stitches leave no gap (1e-11 of
# L = 0.1 m), det F > 0 and the mirror-symmetric scene stays symmetric.
set(_equilibrium
  "all(min_det_F > 0)"
  "max(support_balance) <= 1e-10"
  "max(tie_balance) <= 1e-10"
  "max(max_closed_gap) <= 1e-11 * 0.1"
  "max(symmetry_defect) <= 1e-8")

suture_scene_run_dir(_ref v_wound_reference)
add_test(NAME scenes/v_wound_reference_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_ref}
    "rows == 29" ${_equilibrium} "all(newton_rate[1:] >= 1.8)"
    # the known physics of the scene: the lowest stitch
    # pushes and the flanks below the stitches cross
    "final('tension_1') < 0" "max(flank_overlap) > 1e-4")
set_tests_properties(scenes/v_wound_reference_checks PROPERTIES
  FIXTURES_REQUIRED scene_v_wound_reference)

# Path independence of the elastic final state: sequential vs simultaneous.
suture_scene_run_dir(_sim v_wound_simultaneous)
add_test(NAME scenes/v_wound_paths
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py ${_ref} ${_sim} 1e-6
    tension_1 tension_2 tension_3 tension_4 tension_5 tension_6 tension_7
    energy corner_ux corner_uy)
set_tests_properties(scenes/v_wound_paths PROPERTIES
  FIXTURES_REQUIRED "scene_v_wound_reference;scene_v_wound_simultaneous")

suture_scene_run_dir(_bite v_wound_bite)
add_test(NAME scenes/v_wound_bite_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_bite}
    "rows == 15" ${_equilibrium}
    # 2 increments per stitch: the last triple of residuals clear of
    # round-off is less deep in the quadratic range than with 4 (where
    # the reference scene asserts 1.8); its estimate is 1.76 .. 2.0
    "all(newton_rate[1:] >= 1.7)")
set_tests_properties(scenes/v_wound_bite_checks PROPERTIES
  FIXTURES_REQUIRED scene_v_wound_bite)

# The graded mesh (Mesh/Generator = graded): the mirrored half mesh gives
# the full model's forces to solver tolerance, the full model stays
# symmetric, and the force sum is within 1.2% of the study's reference.
set_property(TEST scenes/graded_bite.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_graded_bite)
suture_scene_run_dir(_graded graded_bite)
add_test(NAME scenes/graded_bite_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_graded}/full
    "rows == 3" ${_equilibrium}
    "abs(sum(final('tension_%d' % k) for k in range(1, 8)) - 1481.2) <= 0.012 * 1481.2")
add_test(NAME scenes/graded_bite_forces
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py ${_graded}/full
    ${_graded}/half_domain 1e-8
    tension_1 tension_2 tension_3 tension_4 tension_5 tension_6 tension_7 energy)
set_tests_properties(scenes/graded_bite_checks scenes/graded_bite_forces
  PROPERTIES FIXTURES_REQUIRED scene_graded_bite)

# An increment that cannot be solved: Newton limited to 3 iterations and one
# cut cannot reach increment 1 (it needs 4-5): exit code 3, a message with
# the increment, the load and the reason, and only increment 0 written.
add_test(NAME scenes/newton_failure
  COMMAND bash ${_src}/expect_failure.sh $<TARGET_FILE:suture>
    ${_scene_dir}/newton_failure ${_src}/failure/newton_failure.prm
    runs/newton_failure 0
    "increment 1 of 28 failed at load" "after 1 cuts"
    "Newton did not converge in 3 iterations" "Increments 0..0 converged")

# The seed paper's incremental scheme (no equilibrium correction) drifts
# from Newton's solution at first order in the increment size.
add_test(NAME scenes/incremental_drift
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/incremental_drift.py
    $<TARGET_FILE:suture> ${_scene_dir}/incremental_drift)

# Half-closed stitches leave half of their reference gap, 0.5 k mm at site k.
suture_scene_run_dir(_half v_wound_half_closed)
add_test(NAME scenes/v_wound_half_closed_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_half}
    "rows == 5" "all(min_det_F > 0)" "max(support_balance) <= 1e-10"
    "max(tie_balance) <= 1e-10"
    "max(abs([final(f'gap_{k}') - 0.5e-3 * k for k in range(1, 8)])) <= 1e-12")
set_tests_properties(scenes/v_wound_half_closed_checks PROPERTIES
  FIXTURES_REQUIRED scene_v_wound_half_closed)

# Adaptive refinement between increments keeps equilibrium and the ties.
suture_scene_run_dir(_adaptive v_wound_adaptive)
add_test(NAME scenes/v_wound_adaptive_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_adaptive}
    "rows == 15" "final('cells') > cells[0]" "all(np.diff(cells) >= 0)"
    ${_equilibrium}
    # the rate of the last solve of each increment (the re-equilibration);
    # after increment 1 it converges in two iterations, too few for a rate
    # (0: a solve of two iterations, too few for a rate; on the p4est mesh
    # three re-equilibrations converge that fast, the other nine are
    # measured)
    "all(newton_rate[2:][newton_rate[2:] > 0] >= 1.7)"
    "sum(newton_rate[2:] > 0) >= 9")
set_tests_properties(scenes/v_wound_adaptive_checks PROPERTIES
  FIXTURES_REQUIRED scene_v_wound_adaptive)

# A refinement study end to end: every run balanced, monotone convergence of
# the stitch-force sum, a reference order in the range of the bite-end
# singularity (measured 0.70; the corner of a rigid tie limits it below the
# smooth-solution orders 2 and 3), Q1 and Q2 extrapolate to the same limit
# (measured 0.13% apart), and adaptive Q2 reaches uniform Q1's finest error
# with at most a quarter of its DoFs (measured about a tenth).
suture_scene_run_dir(_study refinement_study)
add_test(NAME scenes/refinement_study_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_study.py ${_study}
    16 0.4 1.5 0.005 0.25)
set_tests_properties(scenes/refinement_study_checks PROPERTIES
  FIXTURES_REQUIRED scene_refinement_study)
# The same study of a scene read from a file
set_property(TEST scenes/file_refinement_study.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_file_refinement_study)
suture_scene_run_dir(_file_study file_refinement_study)
add_test(NAME scenes/file_refinement_study_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_study.py ${_file_study}
    12 0.6 1.5 0.005 0.25)
set_tests_properties(scenes/file_refinement_study_checks PROPERTIES
  FIXTURES_REQUIRED scene_file_refinement_study)

# The half-domain reduction (Model reductions = half_domain) on the bite
# scene: the half run balances like the whole one once its stitch forces
# count as external loads (support_balance), each tie's force on the left
# flank and on its mirror image cancel (tie_balance), closed stitches sit on
# the centre line and det F > 0; and its table agrees with the full run's
# to solver tolerance (1e-8): the stitch forces, the energy (of the whole
# section), the flank-corner displacement and the flank crossing.
# The stitch forces' error estimate: the whole section's equals the mirrored
# half's, and the sum's effectivity against the scene's converged reference
# (the derivation is in the .prm) is the measured one of a mesh that does
# not resolve the bite ends.
set_property(TEST scenes/error_estimate_bite.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_error_estimate_bite)
suture_scene_run_dir(_estimate error_estimate_bite)
add_test(NAME scenes/error_estimate_bite_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_estimates.py
    ${_estimate}/full --same-as ${_estimate}/half_domain
    --reference 78.693 --effectivity 0.4 0.6)
set_tests_properties(scenes/error_estimate_bite_checks PROPERTIES
  FIXTURES_REQUIRED scene_error_estimate_bite)
# on 2 ranks (the enriched space distributed, the dual problems by KLU): the
# whole section's estimates equal the 1-rank half's
set_property(TEST scenes/error_estimate_bite.mpirun=2.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_error_estimate_bite_mpi)
add_test(NAME scenes/error_estimate_bite_mpi_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_estimates.py
    ${_scene_dir}/error_estimate_bite.${SUTURE_BUILD_SUFFIX}/mpirun=2/runs/error_estimate_bite/full
    --same-as ${_estimate}/half_domain --reference 78.693 --effectivity 0.4 0.6)
# Goal-oriented refinement of the same scene's half from the coarse mesh,
# 6 final-state cycles: the sum within 0.15 N/m (0.19%) of the limit (the
# uniform level 2, 51,410 DoFs, is 0.49 N/m off), and the estimate, here
# extrapolated in the degree (the 2D default), has an effectivity in
# [0.8, 1.25] (measured: error 0.116 N/m at 10,166 DoFs, extrapolated
# estimate 0.109 N/m, effectivity 0.94; the one-degree estimate alone 0.07
# N/m, 0.60).
set_property(TEST scenes/error_estimate_goal_oriented.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_error_estimate_goal_oriented)
suture_scene_run_dir(_goal error_estimate_goal_oriented)
add_test(NAME scenes/error_estimate_goal_oriented_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_estimates.py ${_goal}
    --reference 78.693 --effectivity 0.8 1.25 --max-error 0.15)
set_tests_properties(scenes/error_estimate_goal_oriented_checks PROPERTIES
  FIXTURES_REQUIRED scene_error_estimate_goal_oriented)
# The estimate extrapolated in the degree on the contact scene's coarse
# graded mesh (the derivation of its limit 1555.2 N/m is in the .prm): the
# effectivity in [0.8, 1.25] (measured 1.04; one degree alone 0.52) and
# the corrected sum at least 5 times closer to the limit (measured 25).
set_property(TEST scenes/error_estimate_extrapolated.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_error_estimate_extrapolated)
suture_scene_run_dir(_extrapolated error_estimate_extrapolated)
add_test(NAME scenes/error_estimate_extrapolated_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_estimates.py ${_extrapolated}
    --reference 1555.2 --effectivity 0.8 1.25 --closer 5)
set_tests_properties(scenes/error_estimate_extrapolated_checks PROPERTIES
  FIXTURES_REQUIRED scene_error_estimate_extrapolated)
# on 2 ranks (both enriched spaces distributed): the same estimates to 1e-6
set_property(TEST scenes/error_estimate_extrapolated.mpirun=2.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_error_estimate_extrapolated_mpi)
add_test(NAME scenes/error_estimate_extrapolated_mpi_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_estimates.py
    ${_scene_dir}/error_estimate_extrapolated.${SUTURE_BUILD_SUFFIX}/mpirun=2/runs/error_estimate_extrapolated
    --same-as ${_extrapolated} --reference 1555.2 --effectivity 0.8 1.25)
set_tests_properties(scenes/error_estimate_extrapolated_mpi_checks PROPERTIES
  FIXTURES_REQUIRED "scene_error_estimate_extrapolated;scene_error_estimate_extrapolated_mpi")
# Goal-oriented refinement for stitch 7 alone ('Adaptivity/Goal'), 9
# cycles: its tension within 0.005 N/m of its limit 37.2532 +- 0.002
# (measured 0.0025 off at 17,466 DoFs; uniform level 2, 51,410 DoFs, is 0.62
# off; the limit's derivation is in the .prm).
set_property(TEST scenes/error_estimate_goal_stitch.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_error_estimate_goal_stitch)
suture_scene_run_dir(_goal_stitch error_estimate_goal_stitch)
add_test(NAME scenes/error_estimate_goal_stitch_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_goal_stitch}
    "abs(final('tension_7') - 37.2532) <= 0.005")
set_tests_properties(scenes/error_estimate_goal_stitch_checks PROPERTIES
  FIXTURES_REQUIRED scene_error_estimate_goal_stitch)
set_tests_properties(scenes/error_estimate_bite_mpi_checks PROPERTIES
  FIXTURES_REQUIRED "scene_error_estimate_bite;scene_error_estimate_bite_mpi")
# With contact between the flanks (full closure, Q2 on the coarse mesh):
# the corrected values against the penalised problem solved in Q3 on the
# same mesh, which the one-degree estimate reaches (its enriched Newton
# converged) -- the sum at least 10^4 times closer than Q_h (measured
# 9.3e5; 9.8 from one enriched step), every stitch in its asymptotic range
# at least 10^4 times (measured 1.8e5 .. 3.6e6), and the corrected energy
# and probe displacements at least 10^4 times (measured 2.5e9 for the
# energy, 2.9e5 .. 4.4e5 for the probes); the enriched run
# is in equilibrium and its flanks do press (contact force above 100 N/m,
# measured 129).  On 2 ranks the estimate is the same.
foreach(_scene error_estimate_contact error_estimate_contact_enriched)
  set_property(TEST scenes/${_scene}.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_${_scene})
endforeach()
suture_scene_run_dir(_contact_estimate error_estimate_contact)
suture_scene_run_dir(_contact_enriched error_estimate_contact_enriched)
add_test(NAME scenes/error_estimate_contact_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_estimates.py
    ${_contact_estimate} --enriched ${_contact_enriched}
    --closer 10000 --closer-each 10000 --functionals-closer 10000)
add_test(NAME scenes/error_estimate_contact_enriched_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_contact_enriched}
    ${_equilibrium} "final('contact_force') > 100")
# Where the exact tangent is not positive definite (the penalty's
# curvature in the flanks' relative sliding), Newton goes on with the
# contact's convex tangent and the energy line search: the second increment
# converges without a cut in at most 8 iterations (measured 6; on the
# shifted tangent it stagnated, was cut once and took 22).
add_test(NAME scenes/error_estimate_contact_newton
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_contact_estimate}
    "rows == 3" "max(cuts) == 0" "max(iterations) <= 8")
set_tests_properties(scenes/error_estimate_contact_newton PROPERTIES
  FIXTURES_REQUIRED scene_error_estimate_contact)
set_tests_properties(scenes/error_estimate_contact_checks PROPERTIES
  FIXTURES_REQUIRED "scene_error_estimate_contact;scene_error_estimate_contact_enriched")
set_tests_properties(scenes/error_estimate_contact_enriched_checks PROPERTIES
  FIXTURES_REQUIRED scene_error_estimate_contact_enriched)
set_property(TEST scenes/error_estimate_contact.mpirun=2.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_error_estimate_contact_mpi)
add_test(NAME scenes/error_estimate_contact_mpi_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_estimates.py
    ${_scene_dir}/error_estimate_contact.${SUTURE_BUILD_SUFFIX}/mpirun=2/runs/error_estimate_contact
    --same-as ${_contact_estimate} --enriched ${_contact_enriched}
    --closer 10000 --functionals-closer 10000)
set_tests_properties(scenes/error_estimate_contact_mpi_checks PROPERTIES
  FIXTURES_REQUIRED "scene_error_estimate_contact;scene_error_estimate_contact_mpi;scene_error_estimate_contact_enriched")
# A refinement study with the estimate and contact at full closure (the
# coarse study mesh): the table's estimates are the runs', the flanks
# press in every Q2 run, goal-oriented refinement with the contact share in
# its indicator makes the estimate fall (to at most half, no cycle 25%
# above the one before) and beat Q2 uniform level 1 with at most 0.6 of its
# DoFs (measured 0.53), and the study's plot
# draws the estimated error (the derivation is in the .prm).
set_property(TEST scenes/error_estimate_study_contact.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_error_estimate_study_contact)
suture_scene_run_dir(_study_contact error_estimate_study_contact)
add_test(NAME scenes/error_estimate_study_contact_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_study_estimate.py
    ${_study_contact} ${CMAKE_SOURCE_DIR}/scripts/plot_study.py 0.6
    --contact-force 100)
set_tests_properties(scenes/error_estimate_study_contact_checks PROPERTIES
  FIXTURES_REQUIRED scene_error_estimate_study_contact)

set_property(TEST scenes/half_domain_bite.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_half_domain_bite)
suture_scene_run_dir(_half half_domain_bite)
add_test(NAME scenes/half_domain_bite_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_half}/half_domain
    "rows == 3" ${_equilibrium})
add_test(NAME scenes/half_domain_bite_forces
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py ${_half}/full
    ${_half}/half_domain 1e-8
    tension_1 tension_2 tension_3 tension_4 tension_5 tension_6 tension_7)
add_test(NAME scenes/half_domain_bite_energy
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py ${_half}/full
    ${_half}/half_domain 1e-8 energy)
add_test(NAME scenes/half_domain_bite_displacements
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py ${_half}/full
    ${_half}/half_domain 1e-8 corner_ux corner_uy flank_overlap)
set_tests_properties(scenes/half_domain_bite_checks
  scenes/half_domain_bite_forces scenes/half_domain_bite_energy
  scenes/half_domain_bite_displacements PROPERTIES
  FIXTURES_REQUIRED scene_half_domain_bite)

# The half model with contact (its flank against its mirror image) equals
# the whole section with contact between the flanks to solver tolerance:
# stitch forces, energy, the contact force on the left flank, the corner,
# and the stitch forces' error estimates; the flanks do press (derivation
# in the .prm).
set_property(TEST scenes/half_domain_contact.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_half_domain_contact)
suture_scene_run_dir(_half_contact half_domain_contact)
add_test(NAME scenes/half_domain_contact_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_half_contact}/half_domain
    "rows == 3" "all(min_det_F > 0)" "max(support_balance) <= 1e-10"
    "max(tie_balance) <= 1e-10" "final('contact_force') > 100"
    "final('contact_points') > 0")
# (each group compared to its own scale: N/m, J/m, m)
add_test(NAME scenes/half_domain_contact_forces
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py ${_half_contact}/full
    ${_half_contact}/half_domain 1e-8
    "tension_*" contact_force contact_fx contact_fy)
add_test(NAME scenes/half_domain_contact_energy
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py ${_half_contact}/full
    ${_half_contact}/half_domain 1e-8 energy)
add_test(NAME scenes/half_domain_contact_displacements
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py ${_half_contact}/full
    ${_half_contact}/half_domain 1e-8 corner_ux corner_uy)
# (the half's estimates also bring the sum 5 times closer to the Q3 run of
# the same mesh, as scenes/error_estimate_contact_checks asks of the full)
add_test(NAME scenes/half_domain_contact_estimates
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_estimates.py
    ${_half_contact}/half_domain --same-as ${_half_contact}/full
    --enriched ${_contact_enriched}
    --closer 5)
set_tests_properties(scenes/half_domain_contact_checks
  scenes/half_domain_contact_forces scenes/half_domain_contact_energy
  scenes/half_domain_contact_displacements
  PROPERTIES FIXTURES_REQUIRED scene_half_domain_contact)
set_tests_properties(scenes/half_domain_contact_estimates PROPERTIES
  FIXTURES_REQUIRED "scene_half_domain_contact;scene_error_estimate_contact_enriched")

# AMG-CG with Eisenstat-Walker forcing against UMFPACK on the same scene.
set_property(TEST scenes/v_wound_amg.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_v_wound_amg)
suture_scene_run_dir(_amg v_wound_amg)
add_test(NAME scenes/v_wound_amg_agrees
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py ${_half}/full
    ${_amg} 1e-7
    tension_1 tension_2 tension_3 tension_4 tension_5 tension_6 tension_7)
add_test(NAME scenes/v_wound_amg_state
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py ${_half}/full
    ${_amg} 1e-7 corner_ux corner_uy)
add_test(NAME scenes/v_wound_amg_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_amg}
    "rows == 3" ${_equilibrium})
set_tests_properties(scenes/v_wound_amg_agrees scenes/v_wound_amg_state
  scenes/v_wound_amg_checks PROPERTIES
  FIXTURES_REQUIRED "scene_v_wound_amg;scene_half_domain_bite")

# Hard cases, each with one increment per stitch so that the
# adaptive load stepping meets whole stitch jumps.  The converged ones are
# balanced and tied after every increment; the elastic final state does
# not depend on the load path, so the top-down order and the cut and grown
# single step reach the states of the bottom-up sequences.
foreach(_scene hard_all_ten_stitches hard_top_down hard_wide_wound
    hard_wide_wound_cuts)
  set_property(TEST scenes/${_scene}.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_${_scene})
endforeach()
function(suture_hard_checks name)
  suture_scene_run_dir(_dir ${name})
  add_test(NAME scenes/${name}_checks
    COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_dir} ${ARGN})
  set_tests_properties(scenes/${name}_checks PROPERTIES
    FIXTURES_REQUIRED scene_${name})
endfunction()
suture_hard_checks(hard_all_ten_stitches "rows == 11" ${_equilibrium}
  "all([final(f'gap_{k}') <= 1e-11 * 0.1 for k in range(1, 11)])")
suture_hard_checks(hard_top_down "rows == 8" ${_equilibrium})
suture_hard_checks(hard_wide_wound "rows == 8" ${_equilibrium})
suture_hard_checks(hard_wide_wound_cuts "rows == 2" ${_equilibrium}
  "final('cuts') >= 1")

set(_stitch_columns tension_1 tension_2 tension_3 tension_4 tension_5
  tension_6 tension_7 energy corner_ux corner_uy)
suture_scene_run_dir(_top hard_top_down)
add_test(NAME scenes/hard_top_down_paths
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py ${_ref} ${_top} 1e-6
    ${_stitch_columns})
set_tests_properties(scenes/hard_top_down_paths PROPERTIES
  FIXTURES_REQUIRED "scene_v_wound_reference;scene_hard_top_down")
suture_scene_run_dir(_wide hard_wide_wound)
suture_scene_run_dir(_cuts hard_wide_wound_cuts)
add_test(NAME scenes/hard_wide_wound_cuts_agrees
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py ${_wide} ${_cuts}
    1e-6 ${_stitch_columns})
set_tests_properties(scenes/hard_wide_wound_cuts_agrees PROPERTIES
  FIXTURES_REQUIRED "scene_hard_wide_wound;scene_hard_wide_wound_cuts")

# Hard cases that must stop with their documented message, keeping every
# converged increment: St. Venant-Kirchhoff on the wide wound collapses at
# the apex (stretch far below its limit point 1/sqrt(3)): its cuts creep
# toward the load 6.466 and the fail-fast guard stops them there, before a
# sub-step below 1e-4 of the increment; and with 'Min admissible stretch =
# 0.6' the run stops where the stretch reaches 0.6.
add_test(NAME scenes/hard_svk_wide_wound
  COMMAND bash ${_src}/expect_failure.sh $<TARGET_FILE:suture>
    ${_scene_dir}/svk_wide_wound ${_src}/failure/svk_wide_wound.prm
    runs/svk_wide_wound 6
    "increment 7 of 7 failed at load 6.46"
    "below 'Min step fraction' = 0.0001"
    "St. Venant-Kirchhoff softens in compression" "Increments 0..6 converged")
add_test(NAME scenes/hard_admissible_stretch
  COMMAND bash ${_src}/expect_failure.sh $<TARGET_FILE:suture>
    ${_scene_dir}/admissible_stretch ${_src}/failure/admissible_stretch.prm
    runs/admissible_stretch 2
    "increment 3 of 7 failed at load" "below 'Min admissible stretch' = 0.6"
    "Increments 0..2 converged")

# Checkpoint/restart: a run killed with SIGKILL and resumed with --restart
# ends with the uninterrupted run's table and VTU series.
add_test(NAME scenes/restart
  COMMAND bash ${_src}/restart.sh $<TARGET_FILE:suture> ${_scene_dir}/restart
    ${_src}/restart/restart.prm runs/restart 12)

# Contact between the wound faces: the default scene with
# contact on keeps its equilibrium, ties and symmetry, Newton stays
# quadratic, the contact forces on
# the two flanks cancel, the flanks no longer cross (0.305 mm without
# contact; the penalty leaves a penetration of p / (alpha E') of a face),
# and 'auto' switches contact on before the flanks meet (after increment
# 4, when they have come within 0.12 of a face; no point is in contact at
# the first increment with it) and reaches the same final state.
foreach(_scene v_wound_contact v_wound_contact_auto
    v_wound_contact_auto_at_once)
  set_property(TEST scenes/${_scene}.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_${_scene})
endforeach()
suture_hard_checks(v_wound_contact "rows == 29" ${_equilibrium}
  "max(contact_balance) <= 1e-10" "max(flank_overlap) <= 1e-5"
  "max(relative_penetration) <= 2e-3" "final('contact_force') > 0"
  "final('contact_on') == 1"
  # quadratic wherever the points in contact stay the same (the increment
  # that first meets contact changes its active set while it iterates:
  # measured 1.14 there, 1.79 .. 1.97 elsewhere)
  "all(newton_rate[1:][np.diff(contact_points) == 0] >= 1.7)"
  "min(newton_rate[1:]) >= 1.0")
suture_hard_checks(v_wound_contact_auto "rows == 29" ${_equilibrium}
  "max(contact_balance) <= 1e-10" "max(flank_overlap) <= 1e-5"
  "contact_on[0] == 0" "final('contact_on') == 1"
  "contact_points[np.argmax(contact_on == 1)] == 0")
suture_scene_run_dir(_contact v_wound_contact)
foreach(_auto v_wound_contact_auto v_wound_contact_auto_at_once)
  suture_scene_run_dir(_auto_dir ${_auto})
  add_test(NAME scenes/${_auto}_agrees
    COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py ${_contact}
      ${_auto_dir} 1e-6 ${_stitch_columns} contact_force)
  set_tests_properties(scenes/${_auto}_agrees PROPERTIES
    FIXTURES_REQUIRED "scene_v_wound_contact;scene_${_auto}")
endforeach()
# 'auto' where an increment fails without contact (the St. Venant-Kirchhoff
# wide wound closed in one increment; its .output holds "no equilibrium
# without contact; ... solving the increment again"): the increment solved
# again with contact is in equilibrium, the flanks press (above 100 N/m,
# measured 276), and the final state is that of the same scene with
# contact on from the start, to 1e-6.
foreach(_scene contact_auto_after_failure contact_auto_after_failure_on)
  set_property(TEST scenes/${_scene}.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_${_scene})
endforeach()
suture_hard_checks(contact_auto_after_failure "rows == 2" ${_equilibrium}
  "max(contact_balance) <= 1e-10" "final('contact_on') == 1"
  "final('contact_force') > 100")
suture_scene_run_dir(_after_failure contact_auto_after_failure)
suture_scene_run_dir(_after_failure_on contact_auto_after_failure_on)
add_test(NAME scenes/contact_auto_after_failure_agrees
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py ${_after_failure_on}
    ${_after_failure} 1e-6 ${_stitch_columns} contact_force)
set_tests_properties(scenes/contact_auto_after_failure_agrees PROPERTIES
  FIXTURES_REQUIRED "scene_contact_auto_after_failure;scene_contact_auto_after_failure_on")
# The energy line search where it helps: on the St. Venant-Kirchhoff wide
# wound it carries increment 7 from a load of 6.466 to 6.70 before the
# same material failure.
add_test(NAME scenes/hard_svk_line_search
  COMMAND bash ${_src}/expect_failure.sh $<TARGET_FILE:suture>
    ${_scene_dir}/svk_line_search ${_src}/failure/svk_line_search.prm
    runs/svk_line_search 6
    "increment 7 of 7 failed at load 6.70"
    "St. Venant-Kirchhoff softens in compression" "Increments 0..6 converged")

# near-incompressibility: the mixed formulation on the V-wound
add_test(NAME scenes/locking_v_wound
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/locking_v_wound.py
    $<TARGET_FILE:suture> ${_scene_dir}/locking_v_wound)
set_property(TEST scenes/hard_nearly_incompressible.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_hard_nearly_incompressible)
# superlinear Newton with one increment per stitch: the rate estimate of
# the last residuals clear of round-off is 1.37 .. 3.6 here (the tangent
# itself matches central differences to 1e-11 in unit/incompressible); a
# tangent without the condensed pressure term converges linearly, if at all
suture_hard_checks(hard_nearly_incompressible "rows == 8" ${_equilibrium}
  "all(newton_rate[1:] >= 1.3)" "max(iterations) <= 10")

# 3D: interrupted sutures along the wound
set_property(TEST scenes/v_wound_3d_sutures.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_v_wound_3d_sutures)
set_property(TEST scenes/v_wound_3d_sutures.mpirun=2.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_v_wound_3d_sutures_two_ranks)
suture_hard_checks(v_wound_3d_sutures "rows == 4" ${_equilibrium})
# 3D contact: 'auto' switches it on after the first increment, when the
# faces near the apex have come within 0.185 of a face of each other and
# before any point meets the other face (without contact they would cross
# at the ninth stitch), and contact keeps them apart from there on
set_property(TEST scenes/v_wound_3d_contact.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_v_wound_3d_contact)
suture_hard_checks(v_wound_3d_contact "rows == 11" ${_equilibrium}
  "max(contact_balance) <= 1e-10" "max(flank_overlap) <= 1e-5"
  "max(relative_penetration) <= 2e-3" "final('contact_force') > 0"
  "contact_on[0] == 0" "contact_on[1] == 1" "final('contact_on') == 1"
  "contact_points[1] == 0")

# the stiffening law in the solver
set_property(TEST scenes/v_wound_demiray.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_v_wound_demiray)
suture_hard_checks(v_wound_demiray "rows == 8" ${_equilibrium})
set_property(TEST scenes/hard_svk_coarse.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_hard_svk_coarse)
suture_hard_checks(hard_svk_coarse "rows == 11" ${_equilibrium}
  "all([final(f'gap_{k}') <= 1e-11 * 0.1 for k in range(1, 11)])")

# MPI: the p4est mesh with Trilinos on 1 and 2 ranks gives the
# serial run's stitch forces, energy and displacements to 1e-7 (Newton to
# 1e-10 of the reactions), in 2D (AMG-CG and Amesos KLU) and 3D, balances,
# and writes one .pvtu per increment naming one .vtu per rank
add_test(NAME scenes/mpi_v_wound
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/mpi_v_wound.py
    $<TARGET_FILE:suture> ${DEAL_II_MPIEXEC} ${_scene_dir}/mpi_v_wound)
set_tests_properties(scenes/mpi_v_wound PROPERTIES PROCESSORS 2)
# Adaptive refinement and checkpoint/restart on the p4est mesh: 1 and 2
# ranks refine alike and agree, a killed 2-rank run resumes exactly (also
# on 1 rank), the 3D final state refines alike (mpi_adaptive_restart.py).
add_test(NAME scenes/mpi_adaptive_restart
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/mpi_adaptive_restart.py
    $<TARGET_FILE:suture> ${DEAL_II_MPIEXEC}
    ${_scene_dir}/mpi_adaptive_restart)
set_tests_properties(scenes/mpi_adaptive_restart PROPERTIES PROCESSORS 2)

# Every scene with a NAME.mpirun=2.output: its 2-rank table equals the
# 1-rank one row by row, the same cells and DoFs after every increment and
# the stitch forces, energy, displacements, det F and flank crossing to
# 1e-8 (Newton converges to 1e-10 of the reactions; the partition changes
# only the order of the sums).  Contact, the mixed formulation, the half
# domain, 3D, adaptivity (with the fresh-solve comparison) and a file
# scene's loads and reactions on 2 ranks.
file(GLOB _two_rank_outputs RELATIVE ${_src} ${_src}/*.mpirun=2.output)
foreach(_file ${_two_rank_outputs})
  string(REPLACE ".mpirun=2.output" "" _scene ${_file})
  set_property(TEST scenes/${_scene}.${SUTURE_BUILD_SUFFIX}
    APPEND PROPERTY FIXTURES_SETUP scene_${_scene}_one_rank)
  set_property(TEST scenes/${_scene}.mpirun=2.${SUTURE_BUILD_SUFFIX}
    APPEND PROPERTY FIXTURES_SETUP scene_${_scene}_two_ranks)
  set(_one ${_scene_dir}/${_scene}.${SUTURE_BUILD_SUFFIX}/runs/${_scene})
  set(_two
    ${_scene_dir}/${_scene}.${SUTURE_BUILD_SUFFIX}/mpirun=2/runs/${_scene})
  add_test(NAME scenes/${_scene}_two_ranks
    COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py --every-row
      ${_one} ${_two} 1e-8 cells dofs "tension_*" energy "corner_u*"
      displacement_norm min_det_F flank_overlap "reaction_*" "applied_f*")
  set_tests_properties(scenes/${_scene}_two_ranks PROPERTIES
    FIXTURES_REQUIRED "scene_${_scene}_one_rank;scene_${_scene}_two_ranks")
endforeach()

# The resolved parameter file is exact, also for a study's runs (whose
# entries the study sets): the small-strain run of
# model_reductions_small_closure, run again from its own parameters.prm in
# another folder, repeats its table (the same program on the same input:
# 1e-12).
set_property(TEST scenes/model_reductions_small_closure.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_model_reductions_small_closure)
suture_scene_run_dir(_small model_reductions_small_closure)
add_test(NAME scenes/resolved_parameters_rerun
  COMMAND bash ${_src}/rerun_resolved.sh $<TARGET_FILE:suture>
    ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py ${_small}/small_strain
    ${_scene_dir}/resolved_parameters_rerun 1e-12
    cells dofs "tension_*" energy corner_ux corner_uy displacement_norm
    min_det_F max_strain)
set_tests_properties(scenes/resolved_parameters_rerun PROPERTIES
  FIXTURES_REQUIRED scene_model_reductions_small_closure)

# A damaged checkpoint (its archive, its header, its mesh files) or a
# changed mesh input is refused by --restart with exit 2.
add_test(NAME scenes/restart_refusals
  COMMAND bash ${_src}/restart_refusals.sh $<TARGET_FILE:suture>
    ${_scene_dir}/restart_refusals ${_src}/restart/gmsh.prm
    ${CMAKE_SOURCE_DIR}/parameters/v_wound.geo runs/gmsh)

# A run owns its folder: a second live run is refused, a shorter rerun
# leaves no stale file, log.txt is the console.
add_test(NAME scenes/run_folder
  COMMAND bash ${_src}/run_folder.sh $<TARGET_FILE:suture>
    ${_scene_dir}/run_folder ${_src}/restart/folder.prm)

# Nothing a user owns is deleted or overwritten: the manifest
# of a run's files through a rerun, --restart, --check, a study and 2 ranks;
# a user's folder refused; --restart locks first; a full disk is exit 3
# with no partial file.
add_test(NAME scenes/own_files
  COMMAND bash ${_src}/own_files.sh $<TARGET_FILE:suture> ${DEAL_II_MPIEXEC}
    ${_scene_dir}/own_files ${CMAKE_SOURCE_DIR})
set_tests_properties(scenes/own_files PROPERTIES PROCESSORS 2)

# A singular tangent (made so by SUTURE_TEST_SINGULAR_TANGENT): the failed
# linear solve is a failed increment, exit 3, naming the increment and the
# reason.
add_test(NAME scenes/singular_tangent
  COMMAND bash ${_src}/expect_failure.sh $<TARGET_FILE:suture>
    ${_scene_dir}/singular_tangent ${_src}/failure/singular_tangent.prm
    runs/singular 0
    "increment 1 of 7 failed at load" "the linear solve of iteration 1 failed"
    "The tangent is singular")
set_tests_properties(scenes/singular_tangent PROPERTIES
  ENVIRONMENT SUTURE_TEST_SINGULAR_TANGENT=1)

# An adaptive cycle whose re-equilibration needs a cut: the halved step is
# a different problem (other iterations), converges, and reaches the fresh
# solve's state on the refined mesh.
add_test(NAME scenes/reequilibration_cut
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/reequilibration_cut.py
    $<TARGET_FILE:suture> ${_src}/cut/reequilibration_cut.prm
    ${_scene_dir}/reequilibration_cut)

# A scene of one's own: the V's .geo read as an ordinary mesh
# file, its faces and supports by name, runs as the V's gmsh route does,
# increment by increment; both balance their supports and ties.
foreach(_scene file_v_wound gmsh_v_wound)
  set_property(TEST scenes/${_scene}.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_${_scene})
endforeach()
set(_balance
  "all(min_det_F > 0)"
  "max(support_balance) <= 1e-10"
  "max(tie_balance) <= 1e-10"
  "max(max_closed_gap) <= 1e-11 * 0.1")
suture_scene_run_dir(_file_v file_v_wound)
suture_scene_run_dir(_gmsh_v gmsh_v_wound)
add_test(NAME scenes/file_v_wound_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_file_v}
    "rows == 7" ${_balance})
add_test(NAME scenes/file_v_wound_same
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py --every-row
    ${_file_v} ${_gmsh_v} 1e-10 tension_* energy corner_ux corner_uy
    displacement_norm)
set_tests_properties(scenes/file_v_wound_checks scenes/file_v_wound_same
  PROPERTIES FIXTURES_REQUIRED "scene_file_v_wound;scene_gmsh_v_wound")

# The U-wound from its .geo: curved faces, sites at given arc-length
# fractions, bites.
set_property(TEST scenes/u_wound.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_u_wound)
suture_scene_run_dir(_u u_wound)
add_test(NAME scenes/u_wound_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_u}
    "rows == 6" ${_balance} "all(final('tension_%d' % k) > 0 for k in range(1, 6))")
set_tests_properties(scenes/u_wound_checks PROPERTIES
  FIXTURES_REQUIRED scene_u_wound)

# The U-wound refined between its stitches, two of them on its circular
# floor: the refined floor on the file's circle, the ties across it.
set_property(TEST scenes/u_wound_adaptive.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_u_wound_adaptive)
suture_scene_run_dir(_ua u_wound_adaptive)
add_test(NAME scenes/u_wound_adaptive_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_ua}
    "rows == 6" ${_balance} "final('cells') > 1.1 * column('cells')[0]"
    "all(final('tension_%d' % k) > 0 for k in range(1, 6))")
set_tests_properties(scenes/u_wound_adaptive_checks PROPERTIES
  FIXTURES_REQUIRED scene_u_wound_adaptive)

# Loads on scenes without a wound (tests/scenes/block.geo): a prescribed
# displacement and a dead traction against the exact homogeneous
# plane-strain solution, and a body force with a varying traction against
# the balance law.
foreach(_scene load_prescribed load_traction load_body_force)
  set_property(TEST scenes/${_scene}.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_${_scene})
endforeach()
suture_scene_run_dir(_lp load_prescribed)
add_test(NAME scenes/load_prescribed_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_homogeneous.py ${_lp}
    0.02 0.01 1e6 0.4 "0 0; 0.5 1; 1 0.5" prescribed 0.004)
set_tests_properties(scenes/load_prescribed_checks PROPERTIES
  FIXTURES_REQUIRED scene_load_prescribed)
suture_scene_run_dir(_lt load_traction)
add_test(NAME scenes/load_traction_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_homogeneous.py ${_lt}
    0.02 0.01 1e6 0.4 "0 0; 1 1" traction 2e5)
set_tests_properties(scenes/load_traction_checks PROPERTIES
  FIXTURES_REQUIRED scene_load_traction)
# weight b L H = 1e6 * 2e-4 = 200 N/m, the top's pull int 5e3 x / L dx =
# 50 N/m, both times the factor 0, 0.25, 1 of the curve at loads 0, 0.5, 1
suture_scene_run_dir(_lb load_body_force)
add_test(NAME scenes/load_body_force_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_lb}
    "rows == 3" "all(min_det_F > 0)" "max(support_balance) <= 1e-10"
    "max(abs(load_factor - np.array([0, 0.25, 1]))) <= 1e-14"
    "max(abs(applied_fy + 200 * load_factor)) <= 1e-12 * 200"
    "max(abs(applied_fx - 50 * load_factor)) <= 1e-12 * 50"
    "max(abs(reaction_bottom_y - 200 * load_factor)) <= 1e-10 * 200"
    "max(abs(reaction_bottom_x + 50 * load_factor)) <= 1e-10 * 50"
    "final('max_displacement') > 1e-4")
set_tests_properties(scenes/load_body_force_checks PROPERTIES
  FIXTURES_REQUIRED scene_load_body_force)

# Pre-tension, then stitches: the U opens under the loading phase (rows 0..2)
# and is closed with the tractions held (rows 3..7).
set_property(TEST scenes/u_wound_pretension.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_u_wound_pretension)
suture_scene_run_dir(_up u_wound_pretension)
add_test(NAME scenes/u_wound_pretension_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_up}
    "rows == 8" ${_balance} "all(load_factor[2:] == 1)"
    "all(column('gap_%d' % k)[2] > 1.01 * column('gap_%d' % k)[0] for k in range(1, 6))"
    "all(final('tension_%d' % k) > 0 for k in range(1, 6))")
set_tests_properties(scenes/u_wound_pretension_checks PROPERTIES
  FIXTURES_REQUIRED scene_u_wound_pretension)

# The elliptical excision in 3D (hexahedra of a gmsh file, dermis and
# subcutis regions): balance, ties, det F, the closed faces no longer apart
# and not crossed, and the mirror symmetry of the closed state about x = 0
# (sutures 1 and 5, 2 and 4 pull alike though tied at different times: the
# closed state of a hyperelastic body does not depend on the order).
set_property(TEST scenes/elliptical_excision.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_elliptical_excision)
suture_scene_run_dir(_ee elliptical_excision)
add_test(NAME scenes/elliptical_excision_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_ee}
    "rows == 11" ${_balance} "all(min_det_F > 0)"
    "max(max_closed_gap) <= 1e-11 * 0.03"
    "max(flank_overlap) <= 1e-9"
    "abs(final('tension_1') - final('tension_5')) <= 1e-6 * final('tension_3')"
    "abs(final('tension_2') - final('tension_4')) <= 1e-6 * final('tension_3')"
    "all(final('tension_%d' % k) > 0 for k in range(1, 6))")
set_tests_properties(scenes/elliptical_excision_checks PROPERTIES
  FIXTURES_REQUIRED scene_elliptical_excision)

# A slit through a slab, its walls' ties reaching the base that 'bottom: z'
# holds: the support takes the ties' z components there (both ends held at
# the same z; the run ties 42 of the bites' 45 DoFs), and the closed state
# keeps balance, ties, det F and closure.
set_property(TEST scenes/slit_on_base.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_slit_on_base)
suture_scene_run_dir(_sob slit_on_base)
add_test(NAME scenes/slit_on_base_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_sob}
    "rows == 7" "all(min_det_F > 0)" "max(support_balance) <= 1e-10"
    "max(tie_balance) <= 1e-10" "max(max_closed_gap) <= 1e-11 * 0.022"
    "all(final('tension_%d' % k) > 0 for k in range(1, 4))")
set_tests_properties(scenes/slit_on_base_checks PROPERTIES
  FIXTURES_REQUIRED scene_slit_on_base)

# The same excision under 3% equibiaxial pre-tension first: the wound gapes,
# and each suture then pulls more than 1.2 times what it pulls in the
# stress-free skin (scenes/elliptical_excision: 1.715, 1.294, 1.096 N).
set_property(TEST scenes/elliptical_excision_pretension.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_elliptical_excision_pretension)
suture_scene_run_dir(_eep elliptical_excision_pretension)
add_test(NAME scenes/elliptical_excision_pretension_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_eep}
    "rows == 13" ${_balance} "max(max_closed_gap) <= 1e-11 * 0.03"
    "all(load_factor[2:] == 1)"
    "all(column('gap_%d' % k)[2] > 1.2 * column('gap_%d' % k)[0] for k in range(1, 6))"
    "abs(final('tension_1') - final('tension_5')) <= 1e-6 * final('tension_3')"
    "abs(final('tension_2') - final('tension_4')) <= 1e-6 * final('tension_3')"
    "final('tension_1') > 1.2 * 1.71465 and final('tension_2') > 1.2 * 1.29368 and final('tension_3') > 1.2 * 1.09575")
set_tests_properties(scenes/elliptical_excision_pretension_checks PROPERTIES
  FIXTURES_REQUIRED scene_elliptical_excision_pretension)

# Two tissue regions in series ('Scene/Regions') against the exact split of
# the stretch between them.
set_property(TEST scenes/regions_in_series.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_regions_in_series)
suture_scene_run_dir(_rs regions_in_series)
add_test(NAME scenes/regions_in_series_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_homogeneous.py ${_rs}
    0.02 0.01 1e6 0.4 "0 0; 1 1" series 0.003 4e6 0.3)
set_tests_properties(scenes/regions_in_series_checks PROPERTIES
  FIXTURES_REQUIRED scene_regions_in_series)

# The same with the mixed formulation: a bulk modulus per region.
set_property(TEST scenes/regions_in_series_mixed.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_regions_in_series_mixed)
suture_scene_run_dir(_rsm regions_in_series_mixed)
add_test(NAME scenes/regions_in_series_mixed_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_homogeneous.py ${_rsm}
    0.02 0.01 1e6 0.49 "0 0; 1 1" series_mixed 0.003 4e6 0.45)
set_tests_properties(scenes/regions_in_series_mixed_checks PROPERTIES
  FIXTURES_REQUIRED scene_regions_in_series_mixed)

# The same with the fibre-reinforced law: a fibre family along the pull in
# one half, across it (and so slack) in the other.
set_property(TEST scenes/regions_in_series_goh.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_regions_in_series_goh)
suture_scene_run_dir(_rsg regions_in_series_goh)
add_test(NAME scenes/regions_in_series_goh_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_homogeneous.py ${_rsg}
    0.02 0.01 1e6 0.4 "0 0; 1 1" series_goh 0.003 4e6 0.3
    243.6e3 0.1327 0.1404 0 90)
set_tests_properties(scenes/regions_in_series_goh_checks PROPERTIES
  FIXTURES_REQUIRED scene_regions_in_series_goh)

# A dermis strip in uniaxial tension with the fibre-reinforced law against
# the exact homogeneous state of the same energy (complex-step derivatives)
set_property(TEST scenes/skin_strip_goh.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_skin_strip_goh)
suture_scene_run_dir(_strip skin_strip_goh)
add_test(NAME scenes/skin_strip_goh_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_strip.py ${_strip}
    0.010 0.005 0.002 603870 0.4999 243.6e6 0.1327 0.1404 59)
set_tests_properties(scenes/skin_strip_goh_checks PROPERTIES
  FIXTURES_REQUIRED scene_skin_strip_goh)
# the same strip with the Demiray law calibrated to the tensile means
set_property(TEST scenes/skin_strip_demiray.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_skin_strip_demiray)
suture_scene_run_dir(_strip_d skin_strip_demiray)
add_test(NAME scenes/skin_strip_demiray_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_strip.py ${_strip_d}
    0.010 0.005 0.002 1179921 0.4999 demiray 5.81)
set_tests_properties(scenes/skin_strip_demiray_checks PROPERTIES
  FIXTURES_REQUIRED scene_skin_strip_demiray)

# A follower pressure inside a thick ring: Lame's solution at 100 Pa, the
# resultant p (a + u(a)) on the deformed face at 100 Pa and 100 kPa, and
# Newton's quadratic rate at 100 kPa (the non-symmetric tangent).
set_property(TEST scenes/pressure_ring.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_pressure_ring)
suture_scene_run_dir(_pr pressure_ring)
add_test(NAME scenes/pressure_ring_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_pr}
    "rows == 3" "all(min_det_F > 0)" "max(support_balance) <= 1e-10"
    "abs(max_displacement[1] - 9.8e-7) <= 2e-3 * 9.8e-7"
    "max(abs(applied_fx - 1e5 * load_factor * (0.005 + max_displacement))) <= 1e-7 * 500"
    "max(abs(applied_fy - 1e5 * load_factor * (0.005 + max_displacement))) <= 1e-7 * 500"
    "max(abs(reaction_x_axis_y + applied_fy)) <= 1e-9 * 500"
    "max(abs(reaction_y_axis_x + applied_fx)) <= 1e-9 * 500"
    "max_displacement[2] > 0.1 * 0.005" "newton_rate[2] >= 1.8")
set_tests_properties(scenes/pressure_ring_checks PROPERTIES
  FIXTURES_REQUIRED scene_pressure_ring)

# The pressure at large strain (u(a) = 0.27 a) on a coarse ring refined
# uniformly and adaptively, against the exact axisymmetric solution: order
# 2 under refinement, which needs the new boundary vertices on the file's
# circles (cad_manifold.h); the adaptive run on 2 ranks too.
add_test(NAME scenes/pressure_ring_large
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/pressure_ring_large.py
    $<TARGET_FILE:suture> ${DEAL_II_MPIEXEC} ${_scene_dir}/pressure_ring_large)
set_tests_properties(scenes/pressure_ring_large PROPERTIES PROCESSORS 2)

# Cook's membrane, the large-deformation benchmark with a traction load.
# The free slab of the deal.II code gallery against its published corner
# displacements (13.61 mm on 8 x 8 Q1, 14.22 mm on 4 x 4 Q2; given to
# 0.01 mm, so within 0.005 mm), staying in its plane (the in-plane path
# that 'Indefinite tangent = exact' keeps); the 2D plane-strain membrane
# against the same slab with its faces held in z, increment by increment.
foreach(_scene cook_membrane cook_membrane_plane_strain_3d
    cook_membrane_slab_q1 cook_membrane_slab_q2)
  set_property(TEST scenes/${_scene}.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_${_scene})
endforeach()
foreach(_case "q1;13.61" "q2;14.22")
  list(GET _case 0 _q)
  list(GET _case 1 _published)
  suture_scene_run_dir(_cm cook_membrane_slab_${_q})
  add_test(NAME scenes/cook_membrane_slab_${_q}_checks
    COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_cm}
      "rows == 11" "all(min_det_F > 0)" "max(support_balance) <= 1e-10"
      "abs(final('probe_1_uy') * 1e3 - ${_published}) <= 0.005"
      "max(abs(probe_1_uz)) <= 1e-12"
      "max(abs(reaction_clamped_y + load_factor)) <= 1e-10")
  set_tests_properties(scenes/cook_membrane_slab_${_q}_checks PROPERTIES
    FIXTURES_REQUIRED scene_cook_membrane_slab_${_q})
endforeach()
suture_scene_run_dir(_cm2 cook_membrane)
suture_scene_run_dir(_cm3 cook_membrane_plane_strain_3d)
add_test(NAME scenes/cook_membrane_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_cm2}
    "rows == 11" "all(min_det_F > 0)" "max(support_balance) <= 1e-10"
    "max(abs(applied_fy - 1000 * load_factor)) <= 1e-12 * 1000"
    "max(abs(reaction_clamped_y + 1000 * load_factor)) <= 1e-10 * 1000")
set_tests_properties(scenes/cook_membrane_checks PROPERTIES
  FIXTURES_REQUIRED scene_cook_membrane)
add_test(NAME scenes/cook_membrane_plane_strain_3d_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py --every-row
    ${_cm2} ${_cm3} 1e-8 probe_1_ux probe_1_uy min_det_F min_stretch)
set_tests_properties(scenes/cook_membrane_plane_strain_3d_checks PROPERTIES
  FIXTURES_REQUIRED "scene_cook_membrane;scene_cook_membrane_plane_strain_3d")

# Several wounds in one scene: two separate blocks, a V notch each, their
# meshes translates of each other.  Wound 2 (sites 4..6) pulls as wound 1
# (sites 1..3), and the first block alone ends in wound 1's state; without
# contact and with it (one contact pair holds both wounds' faces).
foreach(_scene two_wounds one_wound two_wounds_contact one_wound_contact)
  set_property(TEST scenes/${_scene}.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_${_scene})
endforeach()
foreach(_variant "" "_contact")
  suture_scene_run_dir(_tw two_wounds${_variant})
  suture_scene_run_dir(_ow one_wound${_variant})
  add_test(NAME scenes/two_wounds${_variant}_checks
    COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_tw}
      "rows == 13" "all(min_det_F > 0)" "max(support_balance) <= 1e-10"
      "max(tie_balance) <= 1e-10" "max(max_closed_gap) <= 1e-11 * 0.03"
      "final('tension_1') > 0"
      "abs(final('tension_4') - final('tension_1')) <= 1e-8 * final('tension_1')"
      "abs(final('tension_5') - final('tension_2')) <= 1e-8 * final('tension_2')"
      "abs(final('tension_6') - final('tension_3')) <= 1e-8 * final('tension_3')"
      "max(abs(column('tension_4')[:7])) == 0")
  set_tests_properties(scenes/two_wounds${_variant}_checks PROPERTIES
    FIXTURES_REQUIRED scene_two_wounds${_variant})
  add_test(NAME scenes/two_wounds${_variant}_one_block
    COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py ${_tw} ${_ow} 1e-8
      tension_1 tension_2 tension_3 corner_ux corner_uy)
  set_tests_properties(scenes/two_wounds${_variant}_one_block PROPERTIES
    FIXTURES_REQUIRED "scene_two_wounds${_variant};scene_one_wound${_variant}")
endforeach()

# Stitches as point pairs ('Scene/Partner points'): the closed state puts
# each entry point where its exit point is.
set_property(TEST scenes/one_wound_oblique.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_one_wound_oblique)
suture_scene_run_dir(_obl one_wound_oblique)
add_test(NAME scenes/one_wound_oblique_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_obl}
    "rows == 7" "all(min_det_F > 0)" "max(support_balance) <= 1e-10"
    "max(tie_balance) <= 1e-10" "max(max_closed_gap) <= 1e-11 * 0.03"
    "abs(final('probe_1_ux') - final('probe_2_ux') - 0.00275) <= 1e-9"
    "abs(final('probe_1_uy') - final('probe_2_uy') - 0.00075) <= 1e-9")
set_tests_properties(scenes/one_wound_oblique_checks PROPERTIES
  FIXTURES_REQUIRED scene_one_wound_oblique)

# The error estimate on a file scene with two wounds: wound 2's estimates
# equal wound 1's, and the corrected sum is closer to the refined limit
# (2 x 33.30 N/m, derived in the .prm) than the sum.
set_property(TEST scenes/two_wounds_estimate.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_two_wounds_estimate)
suture_scene_run_dir(_twe two_wounds_estimate)
add_test(NAME scenes/two_wounds_estimate_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_estimates.py ${_twe}
    --reference 66.60 --pairs 1:4,2:5,3:6 --closer 2)
set_tests_properties(scenes/two_wounds_estimate_checks PROPERTIES
  FIXTURES_REQUIRED scene_two_wounds_estimate)

# Wound-orientation studies: the mirror images of a fibre direction give
# the same closure (the V in 2D, the elliptical excision under pre-tension
# in 3D), the force sum rises as the fibres turn across the wound, and
# isotropically dispersed fibres make every angle alike (the reasons are
# in the .prm files).
foreach(_study orientation_study orientation_study_isotropic
    orientation_study_ellipse)
  set_property(TEST scenes/${_study}.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP scene_${_study})
endforeach()
suture_scene_run_dir(_ori orientation_study)
add_test(NAME scenes/orientation_study_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_orientation.py ${_ori}
    columns 4 mirror 45 -45 increasing 0 45 90)
set_tests_properties(scenes/orientation_study_checks PROPERTIES
  FIXTURES_REQUIRED scene_orientation_study)
suture_scene_run_dir(_ori_iso orientation_study_isotropic)
add_test(NAME scenes/orientation_study_isotropic_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_orientation.py ${_ori_iso}
    columns 2 has tension_sum_error has error_4 same)
set_tests_properties(scenes/orientation_study_isotropic_checks PROPERTIES
  FIXTURES_REQUIRED scene_orientation_study_isotropic)
suture_scene_run_dir(_ori_ell orientation_study_ellipse)
add_test(NAME scenes/orientation_study_ellipse_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_orientation.py ${_ori_ell}
    columns 2 tolerance 1e-6 mirror 30 -30)
set_tests_properties(scenes/orientation_study_ellipse_checks PROPERTIES
  FIXTURES_REQUIRED scene_orientation_study_ellipse)

# Snap-through of the clamped shallow arch by arc-length steps: every arc
# step on shallow-arch theory's closed form Q(xi) (scenes/shallow_arch.prm
# says why each bound holds), on 1 and 2 ranks (whose fixtures the
# two-rank loop above sets).
foreach(_ranks one two)
  if(_ranks STREQUAL "one")
    set(_arch ${_scene_dir}/shallow_arch.${SUTURE_BUILD_SUFFIX}/runs/shallow_arch)
    set(_fixture scene_shallow_arch_one_rank)
  else()
    set(_arch ${_scene_dir}/shallow_arch.${SUTURE_BUILD_SUFFIX}/mpirun=2/runs/shallow_arch)
    set(_fixture scene_shallow_arch_two_ranks)
  endif()
  add_test(NAME scenes/shallow_arch_path_${_ranks}_rank
    COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_arch}/path.txt
      "(xi := 5.5 + probe_1_uy / (1e-3 / 12 ** 0.5)) is not None"
      "(Q := (5.5 - xi) + xi * (5.5 ** 2 - xi ** 2) / 16) is not None"
      "rows >= 40"
      "max(abs(10 * load_factor - Q)) <= 0.005 * 6.794"
      "abs(max(load_factor[xi > 0]) / 0.67940 - 1) <= 0.005"
      "abs(min(load_factor[xi < 0]) / 0.42060 - 1) <= 0.005"
      "all(np.diff(xi) < 0) and max(-np.diff(xi)) <= 0.5"
      "abs(final('load_factor') - 1) <= 1e-12"
      "abs(xi[-1] / -5.287 - 1) <= 0.005"
      "all(min_det_F > 0)"
      # the equilibria between the limit points (xi = +-2.18) are unstable
      # (CHOLMOD finds their tangent indefinite), those outside stable;
      # KLU on 2 ranks cannot tell (-1)
      "all(stable[abs(xi) < 2.0] == 0) and all(stable[abs(xi) > 2.4] == 1) if '${_ranks}' == 'one' else all(stable == -1)")
  set_tests_properties(scenes/shallow_arch_path_${_ranks}_rank PROPERTIES
    FIXTURES_REQUIRED ${_fixture})
endforeach()
# 'Path following = auto' on the same arch (scenes/shallow_arch_auto.prm).
set_property(TEST scenes/shallow_arch_auto.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY
  FIXTURES_SETUP scene_shallow_arch_auto)
suture_scene_run_dir(_auto shallow_arch_auto)
add_test(NAME scenes/shallow_arch_auto_agrees
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py
    ${_scene_dir}/shallow_arch.${SUTURE_BUILD_SUFFIX}/runs/shallow_arch ${_auto}
    1e-6 energy probe_1_uy "reaction_*" min_det_F)
set_tests_properties(scenes/shallow_arch_auto_agrees PROPERTIES
  FIXTURES_REQUIRED "scene_shallow_arch_one_rank;scene_shallow_arch_auto")
add_test(NAME scenes/shallow_arch_auto_path
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_auto}/path.txt
    "(xi := 5.5 + probe_1_uy / (1e-3 / 12 ** 0.5)) is not None"
    "all(increment == 7)"
    "abs(max(load_factor[xi > 0]) / 0.67940 - 1) <= 0.005"
    "abs(min(load_factor[xi < 0]) / 0.42060 - 1) <= 0.005"
    "abs(final('load_factor') - 0.7) <= 1e-12")
set_tests_properties(scenes/shallow_arch_auto_path PROPERTIES
  FIXTURES_REQUIRED scene_shallow_arch_auto)

# The viscous stabilisation ('Solver/Stabilization fraction'): on the
# shallow arch, load control with damping snaps through to the state the
# arc-length run reaches (scenes/shallow_arch_stabilized.prm).
set_property(TEST scenes/shallow_arch_stabilized.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY
  FIXTURES_SETUP scene_shallow_arch_stabilized)
suture_scene_run_dir(_stabilized shallow_arch_stabilized)
add_test(NAME scenes/shallow_arch_stabilized_agrees
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py
    ${_scene_dir}/shallow_arch.${SUTURE_BUILD_SUFFIX}/runs/shallow_arch ${_stabilized}
    1e-6 energy probe_1_uy "reaction_*" min_det_F)
set_tests_properties(scenes/shallow_arch_stabilized_agrees PROPERTIES
  FIXTURES_REQUIRED "scene_shallow_arch_one_rank;scene_shallow_arch_stabilized")
# On a path that needs no damping, the stabilised run's stitch ends are the
# undamped run's (scenes/u_wound_stabilized.prm).
set_property(TEST scenes/u_wound_stabilized.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY
  FIXTURES_SETUP scene_u_wound_stabilized)
suture_scene_run_dir(_u_stabilized u_wound_stabilized)
add_test(NAME scenes/u_wound_stabilized_agrees
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/compare_runs.py ${_u} ${_u_stabilized}
    1e-8 "tension_*" energy corner_ux corner_uy)
set_tests_properties(scenes/u_wound_stabilized_agrees PROPERTIES
  FIXTURES_REQUIRED "scene_u_wound;scene_u_wound_stabilized")
# On the U-wound's floor (scenes/u_floor.inc) load control stops at a limit
# point of the third stitch; with the stabilisation the three close, each
# stitch's end an equilibrium of the undamped problem.
add_test(NAME scenes/u_floor_unstabilized
  COMMAND bash ${_src}/expect_failure.sh $<TARGET_FILE:suture>
    ${_scene_dir}/u_floor_unstabilized ${_src}/failure/u_floor_unstabilized.prm
    runs/u_floor_unstabilized 10
    "increment 11 of 12 failed at load 2.5"
    "below 'Min step fraction' = 0.01"
    "the state has lost stability there"
    "viscous stabilisation through the instability" "Increments 0..10 converged")
set_property(TEST scenes/u_floor_stabilized.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY
  FIXTURES_SETUP scene_u_floor_stabilized)
suture_scene_run_dir(_u_floor u_floor_stabilized)
add_test(NAME scenes/u_floor_stabilized_checks
  COMMAND ${SUTURE_SYSTEM_PYTHON} ${_src}/check_run.py ${_u_floor}
    "rows == 13" "all(min_det_F > 0)"
    "(ends := (load == np.round(load))) is not None"
    "max(support_balance[ends]) <= 1e-10" "max(tie_balance[ends]) <= 1e-10"
    "max(support_balance[~ends]) > 1e-6"
    "max(max_closed_gap) <= 1e-11 * 0.1"
    "sum(dissipated) <= 1e-3 * final('energy')")
set_tests_properties(scenes/u_floor_stabilized_checks PROPERTIES
  FIXTURES_REQUIRED scene_u_floor_stabilized)

suture_private_mpi_folders()
