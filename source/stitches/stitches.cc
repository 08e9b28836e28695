#include <deal.II/base/exceptions.h>
#include <deal.II/base/geometry_info.h>
#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe.h>

#include <suture/stitches/stitches.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  template <int dim>
  std::vector<StitchSite>
  locate_stitch_sites(const Triangulation<dim> &tria,
                      const WoundFaces         &g,
                      const bool                half_domain,
                      const bool                vertices_needed,
                      const unsigned int        wound,
                      const unsigned int        first_site)
  {
    const double                        tol = g.tolerance();
    const unsigned int                  n   = g.n_sites();
    std::vector<StitchSite>             sites(n);
    std::vector<std::set<unsigned int>> left(n), right(n);
    const types::boundary_id left_id  = BoundaryIds::wound_face(wound, false);
    const types::boundary_id right_id = BoundaryIds::wound_face(wound, true);
    for (unsigned int k = 1; k <= n; ++k)
      {
        sites[k - 1].k              = first_site + k;
        sites[k - 1].left_position  = g.site(Flank::left, k);
        sites[k - 1].right_position = g.site(Flank::right, k);
      }
    if (!vertices_needed)
      return sites;

    const auto in_plane = [](const Point<dim> &p) {
      return Point<2>(p[0], p[1]);
    };
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary() &&
            (face->boundary_id() == left_id || face->boundary_id() == right_id))
          {
            const bool is_left = face->boundary_id() == left_id;
            for (const unsigned int v : face->vertex_indices())
              {
                const Point<2> p = in_plane(face->vertex(v));
                for (unsigned int k = 0; k < n; ++k)
                  {
                    const Point<2> &s = is_left ? sites[k].left_position :
                                                  sites[k].right_position;
                    if (p.distance(s) < tol)
                      (is_left ? left : right)[k].insert(face->vertex_index(v));
                  }
              }
          }

    const auto sorted_by_z = [&](const std::set<unsigned int> &vs) {
      std::vector<unsigned int> out(vs.begin(), vs.end());
      if (dim == 3)
        std::sort(out.begin(), out.end(), [&](unsigned int a, unsigned int b) {
          return tria.get_vertices()[a][dim - 1] <
                 tria.get_vertices()[b][dim - 1];
        });
      return out;
    };
    for (unsigned int k = 0; k < n; ++k)
      {
        if (left[k].empty() || (!half_domain && right[k].empty()))
          {
            const Point<2> &x = left[k].empty() ? sites[k].left_position :
                                                  sites[k].right_position;
            throw InputError(
              "stitch site " + std::to_string(first_site + k + 1) + " at (" +
              Utilities::to_string(x[0]) + ", " + Utilities::to_string(x[1]) +
              ") is not a vertex of both wound faces of the mesh: a tie of "
              "single nodes ('Stitches/Bite width' = 0) needs a mesh point "
              "at every site; the flanks ('Geometry/Opening width', 'Notch "
              "depth') are too small or too close for the mesh to resolve "
              "them, or a gmsh file puts no point there (or give the "
              "stitches a bite)");
          }
        if (!half_domain && left[k].size() != right[k].size())
          throw InputError("stitch site " + std::to_string(first_site + k + 1) +
                           " has different vertex counts on the two flanks "
                           "of the mesh: the flanks are too close to tell "
                           "apart ('Geometry/Opening width'), or a gmsh "
                           "file does not mirror its layers");
        sites[k].left_vertices  = sorted_by_z(left[k]);
        sites[k].right_vertices = sorted_by_z(right[k]);
      }
    return sites;
  }

  // --------------------------------------------------------- LoadSequence
  LoadSequence::LoadSequence(const Parameters::Stitches &stitches,
                             const unsigned int          load_increments,
                             const unsigned int          n_wounds)
    : increments_per_stitch(stitches.increments_per_stitch)
    , simultaneous(stitches.mode == Parameters::InsertionMode::simultaneous)
    , load_increments(load_increments)
  {
    for (unsigned int w = 0; w < std::max(n_wounds, 1u); ++w)
      for (const unsigned int k : stitches.sequence())
        order.push_back(w * stitches.n_sites + k);
  }

  unsigned int
  LoadSequence::n_increments() const
  {
    if (order.empty())
      return load_increments;
    return load_increments +
           (simultaneous ? 1 : order.size()) * increments_per_stitch;
  }

  double
  LoadSequence::time(const unsigned int increment) const
  {
    if (increment <= load_increments && load_increments > 0)
      return double(increment) / load_increments;
    return stitch_start() +
           double(increment - load_increments) / increments_per_stitch;
  }

  double
  LoadSequence::stitch_start() const
  {
    return load_increments > 0 ? 1.0 : 0.0;
  }

  const std::vector<unsigned int> &
  LoadSequence::sequence() const
  {
    return order;
  }

  double
  LoadSequence::progress(const unsigned int site, const double t) const
  {
    const auto p = std::find(order.begin(), order.end(), site);
    if (p == order.end())
      return 0;
    const double start =
      stitch_start() + (simultaneous ? 0.0 : double(p - order.begin()));
    // load parameters are multiples of 1 / increments_per_stitch (or their
    // halves after cuts): snap round-off so that a finished stitch is at 1
    const double s = t - start;
    if (s <= 1e-12)
      return 0;
    if (s >= 1 - 1e-12)
      return 1;
    return s;
  }

  double
  LoadSequence::piece_start(const double t) const
  {
    // the windows of the stitches are [start + k, start + k + 1] and the
    // loading phase is [0, 1]: the pieces begin at whole loads (the same
    // snap of round-off as progress())
    return std::max(0.0, std::floor(t + 1e-12));
  }

  namespace
  {
    /** Left-flank DoFs: (dof, (component, reference support point)). */
    template <int dim>
    using FlankDofs =
      std::map<types::global_dof_index, std::pair<unsigned int, Point<dim>>>;

    /** Every rank's left-flank DoFs (gathered), and this rank's own cells
     * on the right flank in @p right_cells. */
    template <int dim>
    FlankDofs<dim>
    left_flank_dofs(
      const Mapping<dim>                                          &mapping,
      const DoFHandler<dim>                                       &dof_handler,
      std::vector<typename DoFHandler<dim>::active_cell_iterator> &right_cells,
      const unsigned int                                           wound)
    {
      const types::boundary_id  left_id = BoundaryIds::wound_face(wound, false);
      const types::boundary_id  right_id = BoundaryIds::wound_face(wound, true);
      const FiniteElement<dim> &fe       = dof_handler.get_fe();
      FlankDofs<dim>            left;
      // (distributed: of the locally relevant DoFs)
      std::map<types::global_dof_index, Point<dim>> support_points;
      DoFTools::map_dofs_to_support_points(mapping,
                                           dof_handler,
                                           support_points);
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_face());
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const auto f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              {
                const auto id = cell->face(f)->boundary_id();
                if (id == right_id)
                  right_cells.push_back(cell);
                if (id != left_id)
                  continue;
                cell->face(f)->get_dof_indices(dofs);
                for (unsigned int i = 0; i < dofs.size(); ++i)
                  left[dofs[i]] = {fe.face_system_to_component_index(i).first,
                                   support_points[dofs[i]]};
              }

      // every rank's, as (dof, component, X) rows
      std::vector<double> mine;
      for (const auto &[dof, cp] : left)
        {
          mine.push_back(dof);
          mine.push_back(cp.first);
          for (unsigned int d = 0; d < dim; ++d)
            mine.push_back(cp.second[d]);
        }
      for (const auto &theirs :
           Utilities::MPI::all_gather(dof_handler.get_communicator(), mine))
        for (std::size_t r = 0; r < theirs.size(); r += 2 + dim)
          {
            Point<dim> X;
            for (unsigned int d = 0; d < dim; ++d)
              X[d] = theirs[r + 2 + d];
            left[types::global_dof_index(theirs[r])] = {
              static_cast<unsigned int>(theirs[r + 1]), X};
          }
      return left;
    }

    /**
     * The weights of the right-flank point @p partner in component @p c,
     * if one of @p right_cells holds it (else none).  A point just off
     * them moves onto the nearest of their faces first: the faces' curve
     * (wound.h) is the coarse mesh's, and where refinement has put the
     * face's new vertices on the file's curved face (cad_manifold.h), the
     * coarse chords lie up to their sagitta outside it.
     */
    template <int dim>
    std::vector<std::pair<types::global_dof_index, double>>
    partner_weights(
      const Mapping<dim> &mapping,
      const std::vector<typename DoFHandler<dim>::active_cell_iterator>
                        &right_cells,
      Point<dim>        &partner,
      const unsigned int c,
      double            &moved)
    {
      moved              = 0;
      const auto weights = [c](const auto &cell, const Point<dim> &unit) {
        std::vector<std::pair<types::global_dof_index, double>> partners;
        const FiniteElement<dim>            &fe = cell->get_fe();
        std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
        cell->get_dof_indices(dofs);
        // the inverse map is accurate to about 1e-10 of the cell in 3D:
        // weights below 1e-8 are its error (a point 1e-8 of the cell off a
        // node), dropped, and the rest scaled to sum to 1 again, so that
        // the tie's forces on the two faces cancel
        double sum = 0;
        for (unsigned int j = 0; j < dofs.size(); ++j)
          if (fe.system_to_component_index(j).first == c)
            {
              const double w = fe.shape_value_component(j, unit, c);
              if (std::abs(w) > 1e-8)
                {
                  partners.emplace_back(dofs[j], w);
                  sum += w;
                }
            }
        for (auto &[j, w] : partners)
          w = std::abs(w / sum - 1) < 1e-12 ? 1.0 : w / sum;
        return partners;
      };
      double     nearest = std::numeric_limits<double>::max();
      Point<dim> nearest_point, nearest_unit;
      typename DoFHandler<dim>::active_cell_iterator nearest_cell;
      for (const auto &cell : right_cells)
        {
          Point<dim> unit;
          try
            {
              unit = mapping.transform_real_to_unit_cell(cell, partner);
            }
          catch (const typename Mapping<dim>::ExcTransformationFailed &)
            {
              continue;
            }
          if (GeometryInfo<dim>::is_inside_unit_cell(unit, 1e-10))
            return weights(cell, unit);
          const Point<dim> on_cell =
            GeometryInfo<dim>::project_to_unit_cell(unit);
          const Point<dim> x =
            mapping.transform_unit_to_real_cell(cell, on_cell);
          if (x.distance(partner) < nearest &&
              x.distance(partner) <= 0.25 * cell->diameter())
            {
              nearest       = x.distance(partner);
              nearest_point = x;
              nearest_unit  = on_cell;
              nearest_cell  = cell;
            }
        }
      if (nearest == std::numeric_limits<double>::max())
        return {};
      partner = nearest_point;
      moved   = nearest;
      return weights(nearest_cell, nearest_unit);
    }

    /** Every line's partners and reference gap (from the partner point
     * that rank found) from the rank whose cell holds the partner, or
     * else from the one that moved it least onto its cells (@p moved, per
     * line: 0 for a point inside); throws if no rank found one. */
    void
    gather_partners(const MPI_Comm             comm,
                    std::vector<TieLine>      &lines,
                    const std::vector<double> &moved)
    {
      // as (line, n, gap, moved, (dof, weight) x n) rows
      std::vector<double> mine;
      for (std::size_t l = 0; l < lines.size(); ++l)
        if (!lines[l].partners.empty())
          {
            mine.push_back(l);
            mine.push_back(lines[l].partners.size());
            mine.push_back(lines[l].reference_gap);
            mine.push_back(moved[l]);
            for (const auto &[j, w] : lines[l].partners)
              {
                mine.push_back(j);
                mine.push_back(w);
              }
          }
      std::vector<bool>   found(lines.size(), false);
      std::vector<double> best(lines.size());
      for (const auto &theirs : Utilities::MPI::all_gather(comm, mine))
        for (std::size_t r = 0; r < theirs.size();)
          {
            const std::size_t  l = theirs[r];
            const unsigned int m = theirs[r + 1];
            if (!found[l] || theirs[r + 3] < best[l])
              {
                lines[l].reference_gap = theirs[r + 2];
                best[l]                = theirs[r + 3];
                lines[l].partners.clear();
                for (unsigned int e = 0; e < m; ++e)
                  lines[l].partners.emplace_back(types::global_dof_index(
                                                   theirs[r + 4 + 2 * e]),
                                                 theirs[r + 5 + 2 * e]);
              }
            found[l] = true;
            r += 4 + 2 * m;
          }
      for (std::size_t l = 0; l < lines.size(); ++l)
        AssertThrow(lines[l].mirrored || found[l],
                    ExcMessage("stitch " + std::to_string(lines[l].site) +
                               ": no right-flank cell holds the partner "
                               "of a left-flank node"));
    }
  } // namespace

  template <int dim>
  std::vector<TieLine>
  make_tie_lines(const Mapping<dim>              &mapping,
                 const DoFHandler<dim>           &dof_handler,
                 const WoundFaces                &g,
                 const std::vector<unsigned int> &tied_sites,
                 const double                     bite_width,
                 const bool                       half_domain,
                 const std::vector<double>       &suture_z,
                 const unsigned int               wound,
                 const unsigned int               first_site)
  {
    const double tol = g.tolerance();
    std::vector<typename DoFHandler<dim>::active_cell_iterator> right_cells;
    const FlankDofs<dim>                                        left =
      left_flank_dofs(mapping, dof_handler, right_cells, wound);

    // interrupted sutures (3D): the nodes within half the bite of a suture
    const auto in_a_suture = [&](const Point<dim> &X) {
      if (dim < 3 || suture_z.empty())
        return true;
      for (const double z : suture_z)
        if (std::abs(X[dim - 1] - z) <= 0.5 * bite_width + tol)
          return true;
      return false;
    };
    for (const double z : suture_z)
      {
        bool found = false;
        for (const auto &entry : left)
          found = found || std::abs(entry.second.second[dim - 1] - z) <=
                             0.5 * bite_width + tol;
        AssertThrow(found,
                    ExcMessage("no left-flank node within half the bite of "
                               "the suture at z = " +
                               std::to_string(z) + " m"));
      }

    std::vector<TieLine> lines;
    std::vector<double>  partner_moved; // per line, see partner_weights
    // the nodes within half the bite of the site, along the left face
    const double                              reach = 0.5 * bite_width + tol;
    std::map<types::global_dof_index, double> arc; // of each left node
    for (const auto &[dof, cp] : left)
      arc[dof] =
        g.arc_length(Flank::left, Point<2>(cp.second[0], cp.second[1]));
    for (const unsigned int k : tied_sites)
      {
        const double s_k = g.site_arc_length(Flank::left, k);
        unsigned int n   = 0;
        for (const auto &[dof, cp] : left)
          {
            const auto &[c, X] = cp;
            if (std::abs(arc[dof] - s_k) > reach || (half_domain && c != 0) ||
                !in_a_suture(X))
              continue;
            Point<dim>     partner = X;
            const Point<2> P       = g.partner(k, arc[dof]);
            partner[0]             = P[0];
            partner[1]             = P[1];

            TieLine line;
            line.site      = first_site + k;
            line.dof       = dof;
            line.component = c;
            line.mirrored  = half_domain;
            double moved   = 0;
            if (!half_domain)
              line.partners =
                partner_weights(mapping, right_cells, partner, c, moved);
            line.reference_gap = partner[c] - X[c];
            lines.push_back(line);
            partner_moved.push_back(moved);
            ++n;
          }
        if (n == 0)
          throw InputError(
            "stitch " + std::to_string(first_site + k) +
            ": no node of the left wound face lies within half the bite "
            "('Stitches/Bite width' = " +
            Utilities::to_string(bite_width) +
            " m) of its site; widen the bite or refine the mesh there");
      }
    gather_partners(dof_handler.get_communicator(), lines, partner_moved);
    return lines;
  }

  void
  make_step_tie_constraints(const std::vector<TieLine>      &lines,
                            const LoadSequence              &load,
                            const double                     f,
                            const double                     t_a,
                            const double                     t_b,
                            const AffineConstraints<double> &base,
                            AffineConstraints<double>       &step,
                            AffineConstraints<double>       &correction,
                            const AffineConstraints<double> *step_base)
  {
    const auto active = [&](const TieLine &line) {
      return load.progress(line.site, t_b) > 0;
    };
    step.clear();
    step.copy_from(step_base != nullptr ? *step_base : base);
    add_tie_constraints(
      lines,
      active,
      [&](const TieLine &line) {
        const double dtau =
          load.progress(line.site, t_b) - load.progress(line.site, t_a);
        return f * dtau * (line.reference_gap - line.insertion_offset);
      },
      step);
    step.close();
    correction.clear();
    correction.copy_from(base);
    add_tie_constraints(
      lines, active, [](const TieLine &) { return 0.0; }, correction);
    correction.close();
  }

  std::set<types::global_dof_index>
  held_tie_dofs(const std::vector<TieLine>      &lines,
                const AffineConstraints<double> &supports,
                const IndexSet                  &owned,
                const MPI_Comm                   comm)
  {
    std::vector<types::global_dof_index> mine;
    const auto                           held = [&](const auto j) {
      if (owned.is_element(j) && supports.is_constrained(j) &&
          supports.get_constraint_entries(j)->empty())
        mine.push_back(j);
    };
    for (const TieLine &line : lines)
      {
        held(line.dof);
        for (const auto &[j, w] : line.partners)
          held(j);
      }
    std::set<types::global_dof_index> all;
    for (const auto &theirs : Utilities::MPI::all_gather(comm, mine))
      all.insert(theirs.begin(), theirs.end());
    return all;
  }

  bool
  partners_held(const TieLine                           &line,
                const std::set<types::global_dof_index> &held)
  {
    for (const auto &[j, w] : line.partners)
      if (w != 0 && held.count(j) == 0)
        return false;
    return true;
  }

  std::vector<TieLine>
  drop_held_ties(std::vector<TieLine>                    &lines,
                 const std::set<types::global_dof_index> &held,
                 const double                             tolerance)
  {
    std::vector<TieLine> kept, contradicted;
    for (const TieLine &line : lines)
      {
        if (held.count(line.dof) == 0)
          {
            kept.push_back(line);
            continue;
          }
        if (partners_held(line, held) &&
            std::abs(line.reference_gap) < tolerance)
          continue; // the support ties the two ends already
        contradicted.push_back(line);
        kept.push_back(line);
      }
    lines = kept;
    return contradicted;
  }

  void
  add_tie_constraints(const std::vector<TieLine>                   &lines,
                      const std::function<bool(const TieLine &)>   &active,
                      const std::function<double(const TieLine &)> &value,
                      AffineConstraints<double>                    &constraints)
  {
    for (const TieLine &line : lines)
      {
        if (!active(line))
          continue;
        if (constraints.is_constrained(line.dof))
          {
            std::ostringstream m;
            m << "stitch " << line.site << " ties left-flank DoF " << line.dof
              << " (component " << line.component
              << "), which is already constrained by a support or a hanging "
                 "node; a stitch may not override another constraint";
            AssertThrow(false, ExcMessage(m.str()));
          }
        constraints.add_line(line.dof);
        constraints.add_entries(line.dof, line.partners);
        constraints.set_inhomogeneity(line.dof,
                                      line.mirrored ? 0.5 * value(line) :
                                                      value(line));
      }
  }

  template std::vector<StitchSite>
  locate_stitch_sites(const Triangulation<2> &,
                      const WoundFaces &,
                      const bool,
                      const bool,
                      const unsigned int,
                      const unsigned int);
  template std::vector<StitchSite>
  locate_stitch_sites(const Triangulation<3> &,
                      const WoundFaces &,
                      const bool,
                      const bool,
                      const unsigned int,
                      const unsigned int);
  template std::vector<TieLine>
  make_tie_lines(const Mapping<2> &,
                 const DoFHandler<2> &,
                 const WoundFaces &,
                 const std::vector<unsigned int> &,
                 const double,
                 const bool,
                 const std::vector<double> &,
                 const unsigned int,
                 const unsigned int);
  template std::vector<TieLine>
  make_tie_lines(const Mapping<3> &,
                 const DoFHandler<3> &,
                 const WoundFaces &,
                 const std::vector<unsigned int> &,
                 const double,
                 const bool,
                 const std::vector<double> &,
                 const unsigned int,
                 const unsigned int);
} // namespace Suture
