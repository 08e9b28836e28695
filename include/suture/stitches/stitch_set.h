#ifndef suture_stitches_stitch_set_h
#define suture_stitches_stitch_set_h

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>

#include <suture/adaptivity/refinement.h>
#include <suture/input/parameters.h>
#include <suture/mesh/wound.h>
#include <suture/stitches/stitches.h>

#include <map>
#include <vector>

/**
 * The stitches of a run as one owner: where they sit, when each is pulled,
 * the tie lines on the current mesh with their insertion offsets, and the
 * displacement each was inserted at.  The driver asks it for the
 * constraints of a load step or a re-equilibration, hands it the fields a
 * refinement or a checkpoint carries, and reads its ties for the forces.
 */
namespace Suture
{
  /**
   * @tparam VectorType the displacement vector of the back end (the
   * insertion states are kept in it; offsets are read from ghosted ones).
   */
  template <int dim, class VectorType>
  class StitchSet
  {
  public:
    explicit StitchSet(const Parameters::AllParameters &parameters)
      : parameters(parameters)
      , sequence(parameters.stitches,
                 parameters.scene.load_increments,
                 parameters.scene.n_wounds())
      , closure_fraction(parameters.stitches.closure_fraction)
      , bite_width(parameters.stitches.bite_width)
      , half_domain(parameters.geometry.domain == Parameters::Domain::left_half)
      , suture_z(dim == 3 ? parameters.stitches.suture_positions(
                              parameters.geometry.wound_length) :
                            std::vector<double>())
      // a refined mesh or a checkpoint (which another partition may read,
      // with other tie lines) recomputes the offsets from these states
      , keep_states(parameters.adaptivity.mode !=
                      Parameters::AdaptiveRefinement::none ||
                    parameters.output.checkpoint_every > 0)
    {}

    /** When each stitch is pulled. */
    const LoadSequence &
    load() const
    {
      return sequence;
    }

    /**
     * The wound faces of the coarse mesh and the sites on them (p4est's
     * refinements keep them vertices); throws InputError if a site of a
     * node-pair tie is not a vertex of its flank, or a bite is wider than
     * the sites' spacing.
     */
    void
    locate(const dealii::Triangulation<dim> &coarse)
    {
      wounds = make_wound_faces(parameters, coarse);
      site_list.clear();
      first_sites.clear();
      for (unsigned int w = 0; w < wounds.size(); ++w)
        {
          const WoundFaces &wound = wounds[w];
          // (the V's bite is checked against its flanks by the parameters)
          if (parameters.mesh.generator == Parameters::MeshGenerator::file &&
              wound.n_sites() > 0 && !(bite_width < wound.site_spacing()))
            throw InputError(
              "parameter 'Stitches/Bite width' = " +
              dealii::Utilities::to_string(bite_width) +
              " is not allowed: it must be below the sites' spacing along "
              "the wound, " +
              dealii::Utilities::to_string(wound.site_spacing()) +
              " m, so that neighbouring bites do not overlap");
          // the V's meshers put a vertex at every site; a mesh file needs
          // one only where a stitch ties single nodes
          first_sites.push_back(site_list.size());
          const std::vector<StitchSite> own =
            locate_stitch_sites(coarse,
                                wound,
                                half_domain,
                                bite_width == 0 ||
                                  parameters.mesh.generator !=
                                    Parameters::MeshGenerator::file,
                                w,
                                first_sites.back());
          site_list.insert(site_list.end(), own.begin(), own.end());
        }
    }

    /** The faces of the (first) wound; of none for a scene of loads
     * alone. */
    const WoundFaces &
    faces() const
    {
      static const WoundFaces none;
      return wounds.empty() ? none : wounds.front();
    }

    /** Every wound's faces, in the order of their sites. */
    const std::vector<WoundFaces> &
    all_wounds() const
    {
      return wounds;
    }

    /** The smallest site spacing of the wounds (the stitch pattern's
     * length scale) [m]; 0 without a wound. */
    double
    site_spacing() const
    {
      double h = 0;
      for (const WoundFaces &wound : wounds)
        h = h == 0 ? wound.site_spacing() : std::min(h, wound.site_spacing());
      return h;
    }

    /** The number of stitch sites of all wounds. */
    unsigned int
    n_sites() const
    {
      return site_list.size();
    }

    const std::vector<StitchSite> &
    sites() const
    {
      return site_list;
    }

    /**
     * The tie lines of every site on this mesh (the open ones too, whose
     * gaps are measured; only the inserted ones are ever constrained).
     * Their offsets are recomputed by take_states().
     */
    void
    make_ties(const dealii::Mapping<dim>    &mapping,
              const dealii::DoFHandler<dim> &dof_handler)
    {
      lines = ties_on(mapping, dof_handler);
    }

    const std::vector<TieLine> &
    ties() const
    {
      return lines;
    }

    /** Drop the tie components a support already ties (@p held, from
     * held_tie_dofs(); drop_held_ties()); returns the lines whose tie the
     * support contradicts. */
    std::vector<TieLine>
    drop_held_ties(const std::set<dealii::types::global_dof_index> &held)
    {
      return Suture::drop_held_ties(lines, held, faces().tolerance());
    }

    /** The tie lines of every site on another space of the same mesh
     * (the error estimate's enriched one); offsets are not kept. */
    std::vector<TieLine>
    ties_on(const dealii::Mapping<dim>    &mapping,
            const dealii::DoFHandler<dim> &dof_handler) const
    {
      std::vector<TieLine> all;
      for (unsigned int w = 0; w < wounds.size(); ++w)
        {
          std::vector<unsigned int> own_sites;
          for (unsigned int k = 1; k <= wounds[w].n_sites(); ++k)
            own_sites.push_back(k);
          const std::vector<TieLine> own = make_tie_lines(mapping,
                                                          dof_handler,
                                                          wounds[w],
                                                          own_sites,
                                                          bite_width,
                                                          half_domain,
                                                          suture_z,
                                                          w,
                                                          first_sites[w]);
          all.insert(all.end(), own.begin(), own.end());
        }
      return all;
    }

    /** The sites the sequence ties, ascending. */
    std::vector<unsigned int>
    tied_sites() const
    {
      std::vector<unsigned int> tied = sequence.sequence();
      std::sort(tied.begin(), tied.end());
      return tied;
    }

    /**
     * Insert the stitches the load step from @p t_a to @p t_b starts, at
     * the displacement @p u (@p u_ghosted: with the tied DoFs as ghosts),
     * and build the step's constraints on @p base (see
     * make_step_tie_constraints(); @p step from @p step_base if given).
     */
    void
    step_constraints(
      const double                             t_a,
      const double                             t_b,
      const VectorType                        &u,
      const VectorType                        &u_ghosted,
      const dealii::AffineConstraints<double> &base,
      dealii::AffineConstraints<double>       &step,
      dealii::AffineConstraints<double>       &correction,
      const dealii::AffineConstraints<double> *step_base = nullptr)
    {
      for (TieLine &line : lines)
        if (sequence.progress(line.site, t_a) == 0 &&
            sequence.progress(line.site, t_b) > 0)
          line.insertion_offset = line.offset(u_ghosted); // inserted now
      if (keep_states)
        for (const unsigned int k : sequence.sequence())
          if (sequence.progress(k, t_a) == 0 && sequence.progress(k, t_b) > 0)
            states[k] = u; // one copy per stitch, not per tie line
      make_step_tie_constraints(lines,
                                sequence,
                                closure_fraction,
                                t_a,
                                t_b,
                                base,
                                step,
                                correction,
                                step_base);
    }

    /** Every stitch tied (the sparsity pattern's constraints) on
     * @p constraints. */
    void
    add_all_ties(dealii::AffineConstraints<double> &constraints) const
    {
      add_tie_constraints(
        lines,
        [](const TieLine &) { return true; },
        [](const TieLine &) { return 0.0; },
        constraints);
    }

    /**
     * After a refinement at load @p t: where the transferred state
     * @p u_ghosted has the ties (@p start) and where they belong
     * (@p target); see reequilibration_offsets().
     */
    void
    reequilibration_offsets(const double         t,
                            const VectorType    &u_ghosted,
                            std::vector<double> &start,
                            std::vector<double> &target) const
    {
      Suture::reequilibration_offsets(
        lines, sequence, closure_fraction, t, u_ghosted, start, target);
    }

    /** The re-equilibration's constraints from @p a to @p b of its pseudo
     * load path; see make_reequilibration_constraints(). */
    void
    reequilibration_constraints(const double                             t,
                                const std::vector<double>               &start,
                                const std::vector<double>               &target,
                                const double                             a,
                                const double                             b,
                                const dealii::AffineConstraints<double> &base,
                                dealii::AffineConstraints<double> &step) const
    {
      make_reequilibration_constraints(
        lines, sequence, t, start, target, a, b, base, step);
    }

    /** The displacement each inserted stitch was inserted at, by site: the
     * fields a refinement or a checkpoint carries besides the state. */
    const std::map<unsigned int, VectorType> &
    insertion_states() const
    {
      return states;
    }

    /**
     * Take the insertion states @p fields of the stitches @p sites carried
     * to a new mesh or partition, and recompute each tie's insertion offset
     * from its stitch's state (@p ghost gives a ghosted copy).
     */
    template <class Ghost>
    void
    take_states(const std::vector<unsigned int> &sites,
                const std::vector<VectorType>   &fields,
                const Ghost                     &ghost)
    {
      AssertDimension(sites.size(), fields.size());
      states.clear();
      for (unsigned int j = 0; j < sites.size(); ++j)
        {
          states[sites[j]]        = fields[j];
          const VectorType &state = ghost(fields[j]);
          for (TieLine &line : lines)
            if (line.site == sites[j])
              line.insertion_offset = line.offset(state);
        }
    }

    /** Forget the insertion states (a solve of the sequence from u = 0). */
    void
    clear_states()
    {
      states.clear();
    }

  private:
    const Parameters::AllParameters &parameters;
    std::vector<WoundFaces>          wounds;
    /** the sites before each wound's first */
    std::vector<unsigned int> first_sites;
    const LoadSequence        sequence;
    const double              closure_fraction;
    const double              bite_width;
    const bool                half_domain;
    const std::vector<double> suture_z;
    const bool                keep_states;

    std::vector<StitchSite>            site_list;
    std::vector<TieLine>               lines;
    std::map<unsigned int, VectorType> states;
  };
} // namespace Suture

#endif
