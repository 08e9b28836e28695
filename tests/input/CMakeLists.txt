## Bad input: each case runs the program in an empty folder and requires exit
## code 2, a message naming the entry, the value and what is allowed, and no
## file written.  Fragments are the parts of the message that must appear.
set(_drv ${CMAKE_CURRENT_SOURCE_DIR}/expect_error.sh)
set(_dir ${CMAKE_CURRENT_SOURCE_DIR})
set(_work ${CMAKE_CURRENT_BINARY_DIR})

function(suture_input_test name prm)
  add_test(NAME input/${name}
    COMMAND bash ${_drv} $<TARGET_FILE:suture> ${_work}/${name} ${prm} ${ARGN})
endfunction()
# the same on 2 MPI ranks
function(suture_input_test_mpi name prm)
  add_test(NAME input/${name}.mpirun=2
    COMMAND ${CMAKE_COMMAND} -E env SUTURE_MPIEXEC=${DEAL_II_MPIEXEC}
      bash ${_drv} $<TARGET_FILE:suture> ${_work}/${name}.mpirun=2 ${prm} ${ARGN})
  set_tests_properties(input/${name}.mpirun=2 PROPERTIES PROCESSORS 2)
endfunction()

suture_input_test(unknown_entry ${_dir}/unknown_entry.prm
  "unknown_entry.prm" "Poisson ratio" "was declared")
suture_input_test(out_of_range ${_dir}/out_of_range.prm
  "Poisson's ratio" "0.7" "-1...0.5")
suture_input_test(bad_selection ${_dir}/bad_selection.prm
  "Constitutive law" "mooney_rivlin" "st_venant_kirchhoff|neo_hookean")
# A file runs one study: a second is refused, naming the first.
suture_input_test(two_studies ${_dir}/two_studies.prm
  "Refinement study/Discretisations" "'q1_uniform'"
  "cannot be combined with a sequence study ('Sequence study/Orders' = '1,2,3')")
suture_input_test(orientation_and_reductions ${_dir}/orientation_and_reductions.prm
  "Orientation study/Angles" "= 0 is not allowed"
  "cannot be combined with a model-reduction study")
suture_input_test(notch_too_deep ${_dir}/notch_too_deep.prm
  "Geometry/Notch depth" "0.025" "must lie in (0, Height = 0.02)")
suture_input_test(flank_elements ${_dir}/flank_elements.prm
  "Mesh/Elements along flank" "15" "multiple of 'Stitches/Number of sites' = 10")
suture_input_test(missing_file ${_work}/missing_file/no_such.prm
  "no_such.prm" "cannot be read")
suture_input_test(missing_geo ${_dir}/missing_geo.prm
  "Mesh/Gmsh geometry file" "no_such_file.geo" "cannot read")
suture_input_test(unwritable_output ${_dir}/unwritable_output.prm
  "not_a_folder/runs/v_wound" "Output/Directory" "cannot be created"
  -- "echo a regular file > not_a_folder")
suture_input_test(study_orders ${_dir}/study_orders.prm
  "Sequence study/Orders" "'2, 3'" "every order must tie the same stitches")
suture_input_test(study_bad_order ${_dir}/study_bad_order.prm
  "Sequence study/Orders" "sideways" "bottom_up, top_down, centre_out")
suture_input_test(verification_3d ${_dir}/verification_3d.prm
  "Verification/Manufactured solution" "v_wound" "2D only")
suture_input_test(adaptive_incremental ${_dir}/adaptive_incremental.prm
  "Adaptivity/Refinement" "between_increments" "Solution mode = newton")
suture_input_test(study_bad_discretisation ${_dir}/study_bad_discretisation.prm
  "Refinement study/Discretisations" "'Q2 uniform 3..1'" "first <= last")
suture_input_test(study_few_levels ${_dir}/study_few_levels.prm
  "Refinement study/Discretisations" "'Q1 uniform' with 2 levels"
  "at least 'Richardson levels' = 3")
suture_input_test(study_surface_point ${_dir}/study_surface_point.prm
  "Refinement study/Surface points" "0.05" "outside the opening")
suture_input_test(reductions_incremental ${_dir}/reductions_incremental.prm
  "Model reductions/Reductions" "'small_strain'" "Solution mode = newton")
suture_input_test(half_domain_asymmetric ${_dir}/half_domain_asymmetric.prm
  "Geometry/Domain" "left_half" "needs a mirror-symmetric scene"
  "the flanks open by 0.003 m (left) and 0.007 m (right)")
suture_input_test(youngs_zero ${_dir}/youngs_zero.prm
  "Young's modulus" "value 0" "1...1e+10")
suture_input_test(youngs_negative ${_dir}/youngs_negative.prm
  "Young's modulus" "-1e6" "1...1e+10")
suture_input_test(youngs_huge ${_dir}/youngs_huge.prm
  "Young's modulus" "1e38" "1...1e+10")
suture_input_test(youngs_tiny ${_dir}/youngs_tiny.prm
  "Young's modulus" "1e-400" "1...1e+10")
suture_input_test(poisson_half ${_dir}/poisson_half.prm
  "Material/Poisson's ratio" "0.5" "must lie in (-1, 0.5)")
suture_input_test(poisson_minus_one ${_dir}/poisson_minus_one.prm
  "Material/Poisson's ratio" "-1" "must lie in (-1, 0.5)")
suture_input_test(stitch_out_of_range ${_dir}/stitch_out_of_range.prm
  "Stitches/Custom order" "11" "site indices must lie in 1..10")
suture_input_test(stitch_repeated ${_dir}/stitch_repeated.prm
  "Stitches/Custom order" "2" "each site may be tied once only")
suture_input_test(stitch_zero ${_dir}/stitch_zero.prm
  "Custom order" "0, 1")
suture_input_test(bite_too_wide ${_dir}/bite_too_wide.prm
  "Stitches/Bite width" "0.002" "so that neighbouring bites do not overlap")
suture_input_test(zero_width ${_dir}/zero_width.prm
  "Geometry/Opening width" "0" "must be > 0")
suture_input_test(malformed_geo ${_dir}/malformed_geo.prm
  "Mesh/Gmsh geometry file" "malformed.geo" "gmsh cannot mesh it")
# Checkpoints: a restart needs a checkpoint of the run, and checkpoints
# cannot hold a refined mesh yet.
suture_input_test(restart_without_checkpoint --restart
  ${_dir}/restart_without_checkpoint.prm
  "--restart" "there is no checkpoint" "Output/Checkpoint every")
suture_input_test(contact_incremental ${_dir}/contact_incremental.prm
  "Contact/Mode" "= on" "Solution mode = newton")
suture_input_test(arc_length_incremental ${_dir}/arc_length_incremental.prm
  "Solver/Path following" "arc-length" "Solution mode' = newton")
suture_input_test(stabilization_arc_length ${_dir}/stabilization_arc_length.prm
  "Solver/Stabilization fraction" "= 0.0002" "Path following' = load control")
suture_input_test(contact_half_domain ${_dir}/contact_half_domain.prm
  "Contact/Surfaces" "left_flank, bottom" "must be left_flank, right_flank")
suture_input_test(mixed_svk ${_dir}/mixed_svk.prm
  "Material/Formulation" "= mixed" "Constitutive law = neo_hookean")
suture_input_test(sutures_2d ${_dir}/sutures_2d.prm
  "Stitches/Suture spacing along z" "0.01" "Geometry/Dimension = 3")
suture_input_test(sutures_off_layer ${_dir}/sutures_off_layer.prm
  "Stitches/Suture spacing along z" "0.007" "between the element layers")
suture_input_test(demiray_exponent ${_dir}/demiray_exponent.prm
  "Material/Stiffening exponent" "0" "must be > 0")

# 'include <file>' in a .prm: the path is relative to the including file's
# folder, the included entries apply, an error names the included file and
# its own line, and a missing or self-including include is refused.
suture_input_test(include_applies ${_dir}/include_applies.prm
  "Geometry/Notch depth" "0.025" "must lie in (0, Height = 0.02)")
suture_input_test(include_error_line ${_dir}/include_error_line.prm
  "line 3 of '${_dir}/parts/misspelt.prm'" "Poisson ratio" "was declared")
suture_input_test(include_missing ${_dir}/include_missing.prm
  "line 5" "include 'parts/no_such_part.prm'"
  "a relative path refers to the folder of the file that includes it")
suture_input_test(include_cycle ${_dir}/include_cycle.prm
  "include 'include_cycle.prm'" "includes itself")
suture_input_test(reductions_contact ${_dir}/reductions_contact.prm
  "Model reductions/Reductions" "'incremental'" "has no contact")
suture_input_test(include_cycle_two ${_dir}/include_cycle_two.prm
  "include '../include_cycle_two.prm'" "includes itself")

# Rough edges: an entry set twice in one file, a run name that
# is no folder of its own, contact without a penalty, a folder holding
# files that no run wrote.
suture_input_test(duplicate_entry ${_dir}/duplicate_entry.prm
  "'Material/Young's modulus' is set twice" "line 3 of" "line 6 of")
suture_input_test(run_name_dot ${_dir}/run_name_dot.prm
  "Output/Run name" "'.'" "the output folder itself")
suture_input_test(contact_penalty_zero ${_dir}/contact_penalty_zero.prm
  "Contact/Penalty factor" "= 0" "must be > 0")
suture_input_test(foreign_folder ${_dir}/foreign_folder.prm
  "output folder 'output/v_wound'" "holds files that no run of this program wrote"
  -- "mkdir -p output/v_wound && echo notes > output/v_wound/notes.txt")
suture_input_test(check_include_cycle --check ${_dir}/include_cycle.prm
  "includes itself")

# An empty parameter file runs the default scene, and says so.
add_test(NAME input/empty_file_warning
  COMMAND bash ${_dir}/expect_warning.sh $<TARGET_FILE:suture> ${_dir}/empty.prm
    "sets no entry: the built-in default scene runs")

# Every error path ends all MPI ranks (a collective error and one rank's).
add_test(NAME input/mpi_error_path
  COMMAND bash ${_dir}/mpi_error_path.sh $<TARGET_FILE:suture> ${DEAL_II_MPIEXEC}
    ${_work}/mpi_error_path ${CMAKE_SOURCE_DIR}/parameters/zhou_bruce_v_wound.prm)
set_tests_properties(input/mpi_error_path PROPERTIES PROCESSORS 2)

# A .geo file is a program: a shell command or a file write in
# it, or in a file it includes, is refused before gmsh runs it, by --check
# too (nothing written: no PWNED file); a mesh gmsh cannot give as
# quadrilaterals, an empty file and unnamed boundaries are bad input.
suture_input_test(geo_system_call --check ${_dir}/geo_system_call.prm
  "Mesh/Gmsh geometry file" "geo_system_call.geo" "uses 'SystemCall'")
suture_input_test(geo_include_call ${_dir}/geo_include_call.prm
  "parts/calls_shell.geo" "uses 'Save'")
suture_input_test(geo_triangles ${_dir}/geo_triangles.prm
  "geo_triangles.geo" "triangles" "needs quadrilaterals")
suture_input_test(geo_no_physical ${_dir}/geo_no_physical.prm
  "geo_no_physical.geo" "belongs to no physical curve")
suture_input_test(geo_empty ${_dir}/geo_empty.prm
  "geo_empty.geo" "defines no surface to mesh")

# The size of a run is estimated from the parameters before anything is
# built: too many DoFs or more memory than the machine has is
# bad input with the numbers; --check prints the estimate (exact for the
# builtin default mesh: 336 cells, 2 x 336 x 2^2 = 2688 DoFs).
suture_input_test(size_refinements ${_dir}/size_refinements.prm
  "'Global refinements' = 12" "5.64e+09 cells" "beyond 'Mesh/Max DoFs' = 2e+07")
suture_input_test(graded_sizes ${_dir}/graded_sizes.prm
  "Mesh/Graded size at bite ends" "0.002" "must be <= 'Graded size at flank' = 0.001")
suture_input_test(graded_size_absurd ${_dir}/graded_size_absurd.prm
  "Mesh/Graded size at flank" "1e-07" "must be >= 1e-5 x 'Geometry/Length' = 1e-06")
suture_input_test(size_memory ${_dir}/size_memory.prm
  "'Mesh/Elements along flank' = 100000000" "more memory than this machine has available")
add_test(NAME input/size_estimate
  COMMAND bash ${_dir}/expect_warning.sh $<TARGET_FILE:suture>
    ${CMAKE_SOURCE_DIR}/parameters/zhou_bruce_v_wound.prm
    "Size estimate: about 336 cells, 2.69e+03 DoFs")
add_test(NAME input/graded_3d_layers
  COMMAND bash ${_dir}/expect_warning.sh $<TARGET_FILE:suture>
    ${_dir}/graded_3d_layers.prm
    "Warning: the graded section" "'Mesh/Elements along wound length' = 4"
    "hexahedra of aspect ratio up to 79.8")
# An opening the mesh cannot resolve: bad input naming the entry, not an
# internal error.
suture_input_test(opening_tiny ${_dir}/opening_tiny.prm
  "stitch site 1" "'Geometry/Opening width'")
# An XML parameter file (deal.II's other format) is not read: the message
# says which format is.
suture_input_test(xml_file ${_dir}/malformed.xml
  "malformed.xml" "read in deal.II's text format" "not as xml")
suture_input_test(direct_limit ${_dir}/direct_limit.prm
  "Linear solver/Direct solver limit" "1.5e5" "'auto' or a whole number of DoFs")
suture_input_test(goal_not_inserted ${_dir}/goal_not_inserted.prm
  "Adaptivity/Goal" "'stitch 9'" "not inserted" "1, 2, 3, 4, 5, 6, 7")
suture_input_test(goal_uniform_study ${_dir}/goal_uniform_study.prm
  "Adaptivity/Goal" "'stitch 1'" "adaptive discretisation of a 'Refinement study'")
# accepted with an adaptive discretisation in the study
add_test(NAME input/goal_in_study
  COMMAND bash ${_dir}/expect_warning.sh $<TARGET_FILE:suture>
    ${_dir}/goal_in_study.prm "parameters and mesh OK")
suture_input_test(error_estimate_mixed ${_dir}/error_estimate_mixed.prm
  "Error estimate/Stitch forces" "true" "'Material/Formulation = displacement' only")

# A scene of one's own (Mesh/Generator = file): a group the
# parameters name that the file lacks, a triangle mesh, a stitch point off
# its face.
suture_input_test(file_missing_group ${_dir}/file_missing_group.prm
  "Scene/Left wound face" "'left flank'" "has no physical curve of that name"
  "'left face'")
suture_input_test(file_support_unknown ${_dir}/file_support_unknown.prm
  "Scene/Supports" "'base'" "has no physical curve of that name")
suture_input_test(file_triangles ${_dir}/file_triangles.prm
  "Mesh/Mesh file" "geo_triangles.geo" "triangles" "needs quadrilaterals")
suture_input_test(geo_mesh_error ${_dir}/geo_mesh_error.prm
  "Mesh/Mesh file" "geo_mesh_error.geo" "gmsh cannot mesh it"
  "Perfect Match failed in quadrangulation")
suture_input_test(file_stitch_off_face ${_dir}/file_stitch_off_face.prm
  "Scene/Stitch points" "point 2 (0.044, 0.018)" "is not on the wound face 'left face'"
  "0.001 m from it")
# A suture's tie where a support holds both walls apart: the stitch, the
# component, the node (the left wall x = 10 mm, the site 1 mm along it, the
# base z = -4 mm), the support and the slit's 2 mm named (exit 2, nothing
# written); on 2 ranks too (every rank decides alike).
suture_input_test(tie_against_support ${_dir}/tie_against_support.prm
  "stitch 1 ties the x displacement" "node at (10, 1, -4) mm"
  "the support of x on 'bottom' holds" "across a gap of 2 mm in x"
  "the stitch and the support contradict" "Scene/Supports")
suture_input_test_mpi(tie_against_support ${_dir}/tie_against_support.prm
  "stitch 1 ties the x displacement" "node at (10, 1, -4) mm"
  "the support of x on 'bottom' holds" "across a gap of 2 mm in x")
suture_input_test(load_bad_expression ${_dir}/load_bad_expression.prm
  "Scene/Tractions" "'right side: 1e3 * time, 0'" "not an expression of x, y and lambda")
suture_input_test(load_components ${_dir}/load_components.prm
  "Scene/Tractions" "'right side: 1e3 * lambda, 0, 0'" "needs 2 components")
suture_input_test(load_on_v ${_dir}/load_on_v.prm
  "Scene/Tractions" "only a scene read from a file")
suture_input_test(load_no_wound_stitches ${_dir}/load_no_wound_stitches.prm
  "Stitches/Stitches inserted" "7 stitches" "has no stitches: set 0")
suture_input_test(load_prescribed_support ${_dir}/load_prescribed_support.prm
  "Scene/Prescribed displacements" "'right side: x = 0.001 * lambda'"
  "that 'Supports' holds at zero")
suture_input_test(load_unknown_group ${_dir}/load_unknown_group.prm
  "Scene/Tractions" "'right edge'" "has no physical curve of that name")
suture_input_test(load_curve_order ${_dir}/load_curve_order.prm
  "Scene/Load curve" "'0.5 2'" "that increase from point to point")
suture_input_test(region_unknown ${_dir}/region_unknown.prm
  "Scene/Regions" "'scar'" "has no physical surface of that name" "'soft', 'stiff'")
suture_input_test(region_bad_law ${_dir}/region_bad_law.prm
  "Scene/Regions" "'stiff: mooney_rivlin 5e6 0.45'" "neo_hookean_decoupled, demiray")
suture_input_test(region_goh_angles ${_dir}/region_goh_angles.prm
  "Scene/Regions" "gasser_ogden_holzapfel 5e6 0.45 0 45 90" "one or two fibre angles")
suture_input_test(goh_without_k1 ${_dir}/goh_without_k1.prm
  "Material/Fibre k1" "0" "must be > 0")
suture_input_test(orientation_without_fibres
  ${_dir}/orientation_without_fibres.prm
  "Orientation study/Angles" "0" "needs fibres to turn")
suture_input_test(orientation_region_angles
  ${_dir}/orientation_region_angles.prm
  "Scene/Regions" "'tissue: ...'" "an orientation study cannot turn")
suture_input_test(orientation_unknown_surface
  ${_dir}/orientation_unknown_surface.prm
  "Orientation study/Skin surface" "'skin'" "has no")
suture_input_test(region_mixed_law ${_dir}/region_mixed_law.prm
  "Scene/Regions" "'stiff: ... 5e+06 0.45'" "needs neo_hookean in every region")
suture_input_test(pressure_amg ${_dir}/pressure_amg.prm
  "Linear solver/Type" "amg_cg" "non-symmetric, which CG cannot solve")
suture_input_test(probe_outside ${_dir}/probe_outside.prm
  "Output/Probe points" "0.03 0.005" "lies outside the mesh")
suture_input_test(load_no_phase ${_dir}/load_no_phase.prm
  "Scene/Load increments" "= 0" "give it at least 1 increment")

# 3D scenes of one's own: tetrahedra, the extruded V's sutures along z, and
# a wound face that does not reach the skin surface
suture_input_test(file_3d_tetrahedra ${_dir}/file_3d_tetrahedra.prm
  "Mesh/Mesh file" "geo_tetrahedra.geo" "tetrahedra" "needs hexahedra")
suture_input_test(file_3d_suture_spacing ${_dir}/file_3d_suture_spacing.prm
  "Stitches/Suture spacing along z" "0.001" "applies to the extruded V only")
suture_input_test(file_3d_face_below_surface
  ${_dir}/file_3d_face_below_surface.prm
  "'left deep face'" "no edges on the skin surface z = 0")

# loads that are not finite: somewhere on their boundary, or at a factor of
# the load curve (checked before any increment; nothing written)
suture_input_test(load_not_finite ${_dir}/load_not_finite.prm
  "Scene/Tractions" "sqrt(x - 0.03)" "evaluates to NaN at (0.02"
  "must be finite")
suture_input_test(load_not_finite_factor ${_dir}/load_not_finite_factor.prm
  "Scene/Body force" "1e3 / (0.5 - lambda)" "evaluates to inf"
  "with lambda = 0.5")
suture_input_test(file_wound_count ${_dir}/file_wound_count.prm
  "Scene/Right wound face" "'right face 1'" "must name one face per wound"
  "'left face 1; left face 2' (2)")
suture_input_test(file_wound_face_twice ${_dir}/file_wound_face_twice.prm
  "Scene/Left wound face" "'left face 1; left face 1'"
  "names the face 'left face 1' twice")
suture_input_test(file_stitch_other_wound ${_dir}/file_stitch_other_wound.prm
  "Scene/Stitch points" "point 5 (0.014, 0.007)"
  "is not on the wound face 'left face 2'" "of its wound, wound by wound")
suture_input_test(file_partner_off_face ${_dir}/file_partner_off_face.prm
  "Scene/Partner points" "point 2 (0.0167, 0.0085)"
  "is not on the wound face 'right face 1'")
suture_input_test(probe_estimate_without_probes
  ${_dir}/probe_estimate_without_probes.prm
  "Error estimate/Probe displacements" "true" "Output/Probe points")

# Nothing run: gmsh parses as a script every file that is not a
# mesh or CAD file by its contents, whatever its name.  A .msh that does not
# begin with $MeshFormat, and a script hidden in a .msh or .pos that a .geo
# includes or merges, are refused before gmsh sees them, through the file
# and the gmsh routes, by the run and by --check, on 1 and 2 ranks: exit 2,
# and no victim.txt written (the Printf in hostile/script.msh).
foreach(_mode run check)
  set(_flag)
  if(_mode STREQUAL check)
    set(_flag --check)
  endif()
  suture_input_test(msh_script_${_mode} ${_flag} ${_dir}/msh_as_mesh_file.prm
    "Mesh/Mesh file" "hostile/script.msh" "not a gmsh mesh file"
    "does not begin with $MeshFormat")
  suture_input_test(geo_includes_msh_${_mode} ${_flag} ${_dir}/geo_includes_msh.prm
    "Mesh/Gmsh geometry file" "hostile/includes_msh.geo" "script.msh', which it reads"
    "a Printf into a file")
  suture_input_test(file_includes_msh_${_mode} ${_flag} ${_dir}/file_includes_msh.prm
    "Mesh/Mesh file" "hostile/includes_msh.geo" "script.msh', which it reads")
  suture_input_test(geo_merges_msh_${_mode} ${_flag} ${_dir}/geo_merges_msh.prm
    "Mesh/Gmsh geometry file" "script.msh" "not a gmsh mesh file")
  suture_input_test(geo_merges_pos_${_mode} ${_flag} ${_dir}/geo_merges_pos.prm
    "Mesh/Gmsh geometry file" "merges 'script.pos'" "neither a .geo script")
endforeach()
suture_input_test_mpi(msh_script ${_dir}/msh_as_mesh_file.prm
  "Mesh/Mesh file" "not a gmsh mesh file")
suture_input_test_mpi(geo_includes_msh ${_dir}/geo_includes_msh.prm
  "Mesh/Gmsh geometry file" "a Printf into a file")

# Lines of any length are read without a recursive regular expression:
# a 2,501-point load curve (about 47 KB) is read, a line
# beyond the stated limit of 100,000 characters is refused naming it, on 1
# and 2 ranks.
add_test(NAME input/long_load_curve
  COMMAND bash -c "python3 -c \"print('include ${_dir}/file_scene.inc'); print('subsection Scene'); print('  set Load curve = ' + '; '.join('%.4f %.6f' % (k / 2500, k / 2500) for k in range(2501))); print('end')\" > long_load_curve.prm && $<TARGET_FILE:suture> --check long_load_curve.prm"
  WORKING_DIRECTORY ${_work})
set_tests_properties(input/long_load_curve PROPERTIES
  PASS_REGULAR_EXPRESSION "long_load_curve.prm: parameters and mesh OK")
set(_long_line "python3 ${_dir}/long_line.py")
suture_input_test(long_line ${_work}/long_line/long.prm
  "long.prm" "line 2 holds 150023 characters" "at most 100000"
  -- ${_long_line})
suture_input_test_mpi(long_line ${_work}/long_line.mpirun=2/long.prm
  "line 2 holds 150023 characters" -- ${_long_line})

# Expressions of Body force and Tractions are checked as those of Pressures
# are, every component.
suture_input_test(body_force_unknown ${_dir}/body_force_unknown.prm
  "Scene/Body force" "rho*g" "muparser can evaluate" "Unexpected token \"rho\"")
suture_input_test(traction_overflow ${_dir}/traction_overflow.prm
  "Scene/Tractions" "1e400" "beyond the largest double")

# Tolerances that double precision cannot meet.
suture_input_test(tolerances_zero ${_dir}/tolerances_zero.prm
  "Solver/Update tolerance" "= 0" "must be >= 1e-15")
suture_input_test(residual_tolerances_zero ${_dir}/residual_tolerances_zero.prm
  "Solver/Relative residual tolerance" "= 0" "'Absolute residual tolerance' = 0")

# A denormal number names the range: Young's modulus by its
# pattern, 1 Pa to 1e10 Pa as documented; another entry by the range a
# double holds.
suture_input_test(youngs_denormal ${_dir}/youngs_denormal.prm
  "Young's modulus" "1e-320" "1...1e+10")
suture_input_test(denormal_value ${_dir}/denormal_value.prm
  "Poisson's ratio" "1e-320" "between 2.2e-308 and 1.8e308")

# A relative file name set in an included file refers to that file's
# folder: include_relative/ holds a decoy of the same name.
add_test(NAME input/include_relative_file
  COMMAND $<TARGET_FILE:suture> --check ${_dir}/include_relative/top.prm)
set_tests_properties(input/include_relative_file PROPERTIES
  PASS_REGULAR_EXPRESSION "top.prm: parameters and mesh OK")

# --check refuses the output folders the run refuses: a folder
# of foreign files, and a folder that cannot be created.
suture_input_test(check_foreign_folder --check ${_dir}/check_foreign_folder.prm
  "output folder 'mine/run'" "holds files that no run of this program wrote"
  -- "mkdir -p mine/run && echo thesis > mine/run/thesis.tex")
suture_input_test(check_unwritable_folder --check ${_dir}/check_unwritable_folder.prm
  "output folder '/proc/suture-run'" "cannot be created")

# Under-integration that leaves the element rank-deficient: Q1
# with one Gauss point (hourglass modes spoiled tension_1 by 73%) and Q2
# with two per direction, refused before the run.
suture_input_test(quadrature_q1_one_point ${_dir}/quadrature_q1_one_point.prm
  "Finite element/Quadrature order" "= 1" "at least p + 1 = 2" "rank-deficient")
suture_input_test(quadrature_q2_two_points ${_dir}/quadrature_q2_two_points.prm
  "Finite element/Quadrature order" "= 2" "at least p + 1 = 3")

# A bite narrower than any face: refused with the floor, on the
# V and in a file scene, instead of a stagnating Newton.
suture_input_test(bite_width_tiny ${_dir}/bite_width_tiny.prm
  "Stitches/Bite width" "1e-11" "at least 1e-6 x the flank length = 1.58114e-08 m")
suture_input_test(bite_width_tiny_file ${_dir}/bite_width_tiny_file.prm
  "Stitches/Bite width" "1e-11" "wound face 'left flank' = 1.58114e-08 m")

# Two stitch points at one place: said so, not a bite-width
# message about a spacing of 0 m.
suture_input_test(stitch_points_coincide ${_dir}/stitch_points_coincide.prm
  "Scene/Stitch points" "sites 1 and 2 coincide at (0.0483333, 0.01)")

# Invisible characters are named with their column.
suture_input_test(nbsp ${_dir}/nbsp.prm
  "nbsp.prm', line 3, column 14" "a no-break space (U+00A0)")
suture_input_test(bom ${_dir}/bom.prm
  "bom.prm', line 1, column 1" "a UTF-8 byte-order mark (U+FEFF)")

# An unknown subsection after an include names the line of the file it is
# in, not of the expanded text (line 5 of it here).
suture_input_test(include_lines ${_dir}/include_lines/top.prm
  "line 4 of '${_dir}/include_lines/top.prm'" "no such subsection" "Geometri")

# Broken meshes, each beside a proper mesh of the same cells
# (meshes/two_quads.msh, which --check accepts): a bow-tie cell, two
# coincident vertices (a hidden crack) and a patch held by nothing, on 1
# and 2 ranks.
suture_input_test(mesh_self_intersecting ${_dir}/mesh_self_intersecting.prm
  "Mesh/Mesh file" "its cell at (15, 5) mm is inverted, self-intersecting")
suture_input_test(mesh_coincident_nodes ${_dir}/mesh_coincident_nodes.prm
  "Mesh/Mesh file" "two of its vertices coincide at (10, 0) mm" "a crack")
suture_input_test(mesh_floating_patch ${_dir}/mesh_floating_patch.prm
  "Mesh/Mesh file" "the cell at (5, 25) mm is held by nothing")
suture_input_test_mpi(mesh_floating_patch ${_dir}/mesh_floating_patch.prm
  "the cell at (5, 25) mm is held by nothing")
add_test(NAME input/mesh_two_quads_control
  COMMAND bash -c "sed 's|meshes/floating_patch|${_dir}/meshes/two_quads|' ${_dir}/mesh_floating_patch.prm > two_quads.prm && $<TARGET_FILE:suture> --check two_quads.prm"
  WORKING_DIRECTORY ${_work})
set_tests_properties(input/mesh_two_quads_control PROPERTIES
  PASS_REGULAR_EXPRESSION "two_quads.prm: parameters and mesh OK")

# A 3D wound scene meshed with its skin surface at z = 5 mm:
# refused with the convention (skin surface z = 0, tissue below).
suture_input_test(mesh_above_skin ${_dir}/mesh_above_skin.prm
  "Mesh/Mesh file" "block_above_skin.geo" "reaches z = 0.005" "skin surface at z = 0")

# A .geo far too fine for its size: its cells estimated from
# its curves' mesh (made in a moment) and refused before gmsh meshes the
# surface; the estimate of the same file at 0.3 mm is 22,222 cells, and
# gmsh makes 25,954.
suture_input_test(mesh_over_fine ${_dir}/mesh_over_fine.prm
  "'Mesh/Mesh file' = meshes/over_fine.geo" "about 2e+07 cells, estimated from its curves' mesh"
  "beyond 'Mesh/Max DoFs' = 2e+07")

# The same hostile inputs in studies: a sequence and a
# refinement study, run and --check.
foreach(_mode run check)
  set(_flag)
  if(_mode STREQUAL check)
    set(_flag --check)
  endif()
  suture_input_test(geo_includes_msh_study_${_mode} ${_flag}
    ${_dir}/geo_includes_msh_study.prm "Mesh/Gmsh geometry file" "a Printf into a file")
  suture_input_test(msh_script_study_${_mode} ${_flag}
    ${_dir}/msh_script_study.prm "Mesh/Mesh file" "not a gmsh mesh file")
endforeach()

suture_private_mpi_folders()
