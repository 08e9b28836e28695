// What a study takes of a run: samples of the final states and the
// profile of a skin surface.

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <suture/assembly/mixed.h>
#include <suture/driver/force_errors.h>
#include <suture/driver/run_quantities.h>
#include <suture/driver/study_sampler.h>
#include <suture/input/parameters.h>
#include <suture/io/postprocess.h>
#include <suture/stitches/stitch_set.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <set>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  double
  StudySample::quantity(const std::string &name) const
  {
    for (const auto &[n, v] : quantities)
      if (n == name)
        return v;
    return std::numeric_limits<double>::quiet_NaN();
  }

  double
  StudySample::estimated_error(const std::string &name) const
  {
    for (const auto &[n, v] : estimated_errors)
      if (n == name)
        return v;
    return std::numeric_limits<double>::quiet_NaN();
  }

  template <int dim, class LA>
  StudySampler<dim, LA>::StudySampler(const RunView<dim, LA> &view,
                                      const RunRequest       &request)
    : view(view)
    , request(request)
  {}

  template <int dim, class LA>
  const std::vector<StudySample> &
  StudySampler<dim, LA>::samples() const
  {
    return recorded;
  }

  template <int dim, class LA>
  void
  StudySampler<dim, LA>::record(const double t, const unsigned int cycle)
  {
    const RunCounters &counts = view.counters();
    StudySample        s;
    s.cycle = cycle;
    s.cells = view.dof_handler().get_triangulation().n_global_active_cells();
    s.dofs  = view.dof_handler().n_dofs();
    s.newton_iterations = counts.iterations();
    s.wall_time         = view.wall_time();
    s.assembly_time     = counts.assembly_time;
    s.solve_time        = counts.solve_time;
    const auto times =
      view.timer().get_summary_data(TimerOutput::total_wall_time);
    s.output_time = times.count("output") ? times.at("output") : 0.0;

    double     tension_sum = 0;
    const auto forces      = tied_stitch_forces(view);
    for (const auto &f : forces)
      {
        s.quantities.emplace_back("tension_" + std::to_string(f.site),
                                  f.tension);
        tension_sum += f.tension;
      }
    s.quantities.emplace_back("tension_sum", tension_sum);
    if (ForceErrors<dim, LA> *estimate = view.errors())
      {
        const std::vector<GoalEstimate> &errors =
          estimate->stitch_errors(forces);
        for (unsigned int j = 0; j < forces.size(); ++j)
          s.estimated_errors.emplace_back("tension_" +
                                            std::to_string(forces[j].site),
                                          errors[j].error);
        s.estimated_errors.emplace_back("tension_sum",
                                        estimate->sum_error().error);
        // of the sample's quantities, the energy
        for (const auto &[name, e] : estimate->functional_errors())
          if (name == "energy")
            s.estimated_errors.emplace_back(name, e.error);
      }
    s.quantities.emplace_back("energy", section_energy(view));
    add_surface_points(s);
    s.quantities.emplace_back("max_principal_stress", max_principal_stress(t));
    recorded.push_back(s);
  }

  template <int dim, class LA>
  void
  StudySampler<dim, LA>::add_surface_points(StudySample &s) const
  {
    const std::vector<Point<dim>> points =
      view.scene().top_points(request.surface_x);
    for (std::size_t i = 0; i < points.size(); ++i)
      {
        // a point right of the centre line of a half domain is the mirror
        // image of one in it
        bool             flipped = false;
        const Point<dim> p  = view.scene().modelled_point(points[i], flipped);
        Vector<double>   up = point_displacement(view.mapping(),
                                               view.dof_handler(),
                                               view.ghosted_solution(),
                                               p);
        if (flipped)
          up[0] = -up[0];
        std::ostringstream name;
        name << "(" << request.surface_x[i] << ")";
        s.quantities.emplace_back("ux" + name.str(), up[0]);
        s.quantities.emplace_back("uy" + name.str(), up[1]);
      }
  }

  template <int dim, class LA>
  double
  StudySampler<dim, LA>::max_principal_stress(const double t) const
  {
    const auto             &stitches = view.stitches();
    std::vector<Point<dim>> singular;
    if (view.scene().has_wound())
      for (const WoundFaces &wound : stitches.all_wounds())
        {
          Point<dim> apex;
          apex[0] = wound.start(Flank::left)[0];
          apex[1] = wound.start(Flank::left)[1];
          singular.push_back(apex);
        }
    for (const StitchSite &site : stitches.sites())
      if (stitches.load().progress(site.k, t) > 0)
        for (const Point<2> &x : {site.left_position, site.right_position})
          {
            Point<dim> q;
            q[0] = x[0];
            q[1] = x[1];
            singular.push_back(q);
          }
    const auto &u        = view.ghosted_solution();
    const auto  pressure = pressure_field(view, u);
    return max_first_principal_stress(view.mapping(),
                                      view.dof_handler(),
                                      view.quadrature(),
                                      view.material(),
                                      u,
                                      singular,
                                      request.exclusion_radius,
                                      pressure.get(),
                                      view.region_laws());
  }

  template <int dim, class LA>
  std::vector<ProfilePoint>
  StudySampler<dim, LA>::surface_profile() const
  {
    const std::set<types::boundary_id> ids =
      view.scene().surface(request.profile_surface, view.boundary_names());
    const Tensor<1, 3> &normal = request.profile_normal;
    Tensor<1, dim>      n;
    for (unsigned int d = 0; d < dim; ++d)
      n[d] = normal[d] / normal.norm();
    const auto &u = view.ghosted_solution();
    // this rank's vertices as (x, y[, z], u.n) rows
    std::vector<double>    rows;
    std::set<unsigned int> seen;
    for (const auto &cell : view.dof_handler().active_cell_iterators())
      if (cell->is_locally_owned())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary() && ids.count(face->boundary_id()) > 0)
            for (const unsigned int v : face->vertex_indices())
              if (seen.insert(face->vertex_index(v)).second)
                {
                  double un = 0;
                  for (unsigned int c = 0; c < dim; ++c)
                    un += n[c] * u[face->vertex_dof_index(v, c)];
                  for (unsigned int d = 0; d < dim; ++d)
                    rows.push_back(face->vertex(v)[d]);
                  rows.push_back(un);
                }
    std::vector<ProfilePoint> profile;
    for (const std::vector<double> &part :
         Utilities::MPI::all_gather(view.dof_handler().get_communicator(),
                                    rows))
      for (std::size_t i = 0; i + dim < part.size(); i += dim + 1)
        profile.emplace_back(std::vector<double>(part.begin() + i,
                                                 part.begin() + i + dim),
                             part[i + dim]);
    // a vertex on the border of two ranks' cells comes twice
    std::sort(profile.begin(), profile.end(), [](const auto &a, const auto &b) {
      return a.first < b.first;
    });
    profile.erase(std::unique(profile.begin(),
                              profile.end(),
                              [](const auto &a, const auto &b) {
                                return a.first == b.first;
                              }),
                  profile.end());
    return profile;
  }

  template class StudySampler<2, SerialAlgebra>;
  template class StudySampler<3, SerialAlgebra>;
  template class StudySampler<2, DistributedAlgebra>;
  template class StudySampler<3, DistributedAlgebra>;
} // namespace Suture
