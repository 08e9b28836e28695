#ifndef suture_input_parameters_h
#define suture_input_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

#include <suture/adaptivity/adaptivity_parameters.h>
#include <suture/adaptivity/error_estimate_parameters.h>
#include <suture/assembly/contact_parameters.h>
#include <suture/assembly/finite_element_parameters.h>
#include <suture/input/input_error.h>
#include <suture/io/output_parameters.h>
#include <suture/material/material_parameters.h>
#include <suture/mesh/boundary_conditions_parameters.h>
#include <suture/mesh/geometry_parameters.h>
#include <suture/mesh/mesh_parameters.h>
#include <suture/mesh/scene_parameters.h>
#include <suture/solver/linear_solver_parameters.h>
#include <suture/solver/solver_parameters.h>
#include <suture/stitches/stitch_parameters.h>
#include <suture/studies/model_reductions_parameters.h>
#include <suture/studies/orientation_study_parameters.h>
#include <suture/studies/refinement_study_parameters.h>
#include <suture/studies/sequence_study_parameters.h>
#include <suture/studies/verification_parameters.h>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

/**
 * The parameter file as a whole: the composer of the sections.  Each
 * section is declared, parsed and checked by the module that owns it, in
 * that module's `*_parameters.h` (mesh/geometry_parameters.h, ...); this
 * header assembles them into AllParameters, reads a file (includes, the
 * checks of its lines) and runs every section's check.  A translation unit
 * that needs one section includes that section's header, not this one.
 * SI units throughout (m, Pa, N), stated in each entry's documentation.
 */
namespace Suture
{

  namespace Parameters
  {
    /** The whole parameter file. */
    struct AllParameters
    {
      Geometry           geometry;
      Mesh               mesh;
      FiniteElement      finite_element;
      Material           material;
      Stitches           stitches;
      BoundaryConditions boundary_conditions;
      Scene              scene;
      Solver             solver;
      LinearSolver       linear_solver;
      Output             output;
      Contact            contact;
      SequenceStudy      sequence_study;
      OrientationStudy   orientation_study;
      Verification       verification;
      Adaptivity         adaptivity;
      RefinementStudy    refinement_study;
      ModelReductions    model_reductions;
      ErrorEstimate      error_estimate;

      /** Folder of the parameter file; relative file entries refer to it. */
      std::string input_directory;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);

      /**
       * Checks that a Patterns:: check on a single entry cannot do (e.g.
       * the notch must fit into the section): each section's validate() in
       * turn.  Throws InputError naming the entries.
       */
      void
      validate() const;

      /** Whether a study that runs the displacement formulation only (model
       * reductions, a manufactured solution) is set. */
      bool
      displacement_study() const;

      /** Refuses a second study in one file, naming both. */
      void
      check_one_study() const;

      /** A file entry resolved against input_directory when relative. */
      std::string
      resolve_path(const std::string &file) const;
    };

    /**
     * Declare everything, read @p filename, parse and validate.  On any
     * error throws InputError whose message names the entry, the value and
     * what is allowed; @p prm then holds the file's values for writing the
     * resolved set.
     */
    AllParameters
    read(const std::string &filename, dealii::ParameterHandler &prm);

    /**
     * The parameters @p prm holds, parsed and validated (relative file
     * entries refer to @p input_directory).  A study sets a run's entries
     * in the handler (set_entry()) and takes the run's struct from it: the
     * handler is the one representation, and the resolved file a run
     * writes is exactly what it ran with.
     */
    AllParameters
    parse(dealii::ParameterHandler &prm, const std::string &input_directory);

    /**
     * Set entry @p entry of subsection @p section of @p prm to @p value: a
     * study records in each run's parameters what that run used.
     */
    void
    set_entry(dealii::ParameterHandler &prm,
              const std::string        &section,
              const std::string        &entry,
              const std::string        &value);
  } // namespace Parameters
} // namespace Suture

#endif
