#ifndef suture_studies_orientation_study_parameters_h
#define suture_studies_orientation_study_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <suture/input/input_error.h>
#include <suture/mesh/scene_parameters.h>
#include <suture/solver/solver_parameters.h>

#include <string>
#include <vector>

/**
 * The Orientation study section: one run per fibre angle to the wound.
 */
namespace Suture
{
  namespace Parameters
  {
    /**
     * A wound-orientation study: the same scene run once per angle of the
     * fibres of the fibre-reinforced law to the wound's long axis, with a
     * report of the stitch forces, the energy, the stress and the skin
     * surface's profile per angle.
     */
    struct OrientationStudy
    {
      /** the fibres' angles to the wound's long axis [degrees] (empty: no
       * study) */
      std::vector<double> angles;
      /** the long axis as an angle in the fibre plane, measured as
       * 'Material/Fibre angles' are [degrees] */
      double wound_axis = 0;
      /** the boundary whose displacement along the fibre plane's normal
       * is the surface profile ('top': the built-in V's; empty: none) */
      std::string skin_surface;
      /** the largest first principal stress is taken farther than this
       * from the stitches and the apex [m] */
      double exclusion_radius = 0;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, given the few values of other
       * sections they depend on; throws InputError naming the entry, the
       * value and what is allowed. */
      void
      validate(const bool                        file_scene,
               const SolutionMode                solution_mode,
               const ConstitutiveLaw             law,
               const std::vector<Scene::Region> &regions) const;
    };
  } // namespace Parameters
} // namespace Suture

#endif
