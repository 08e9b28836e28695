#ifndef suture_stitches_stitch_parameters_h
#define suture_stitches_stitch_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <suture/input/input_error.h>
#include <suture/mesh/geometry_parameters.h>

#include <string>
#include <vector>

/**
 * The Stitches section: sites, which are tied, in what order, the bite.
 */
namespace Suture
{
  namespace Parameters
  {
    /** Order in which the stitches are tied. */
    enum class InsertionOrder
    {
      bottom_up,
      top_down,
      /** the middle stitch of 1..m first, then alternately above and below */
      centre_out,
      custom
    };

    /** Whether the stitches are pulled closed one after the other or all at
     * once. */
    enum class InsertionMode
    {
      sequential,
      simultaneous
    };

    /**
     * Stitch sites on the two flanks, which of them are tied and in which
     * order, and how each tie is applied.
     */
    struct Stitches
    {
      unsigned int              n_sites;
      unsigned int              n_inserted;
      InsertionOrder            order;
      std::vector<unsigned int> custom_order;
      InsertionMode             mode;
      unsigned int              increments_per_stitch;
      double                    closure_fraction;
      double                    bite_width;
      /** 3D: distance between interrupted sutures along z (0: one
       * continuous tie along the whole wound length) */
      double suture_spacing;
      /** arc-length fractions of the sites along the wound faces (empty:
       * k / n) */
      std::vector<double> site_fractions;

      /** The sites' arc-length fractions: the given ones, or k / n for
       * k = 1..n. */
      std::vector<double>
      fractions() const;

      /**
       * 3D: the z of the interrupted sutures, n = floor(W / spacing) of
       * them, centred on the wound length W (empty: continuous ties).
       */
      std::vector<double>
      suture_positions(const double wound_length) const;

      /**
       * The stitches to tie, 1-based site indices (1 = lowest, n = top
       * corner), in the order they are tied.
       */
      std::vector<unsigned int>
      sequence() const;

      /**
       * The sequence an order given by name (bottom_up, top_down,
       * centre_out, for the stitches inserted) or as a comma-separated list
       * of sites would tie.  Throws InputError naming @p entry otherwise.
       */
      std::vector<unsigned int>
      sequence_of(const std::string &order, const std::string &entry) const;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, given the few values of other
       * sections they depend on; throws InputError naming the entry, the
       * value and what is allowed. */
      void
      validate(const Geometry    &geometry,
               const bool         file_scene,
               const unsigned int elements_along_wound_length) const;
    };
  } // namespace Parameters
} // namespace Suture

#endif
