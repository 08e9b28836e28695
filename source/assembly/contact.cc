#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/lapack_full_matrix.h>

#include <suture/assembly/contact.h>
#include <suture/solver/linear_algebra.h>

#include <Sacado.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace Suture
{
  using namespace dealii;

  namespace
  {
    /**
     * The 1D Lagrange polynomials of the nodes @p s at @p xi, with their
     * first and second derivatives: [0][a] = N_a, [1][a] = N_a', [2][a] =
     * N_a''.
     */
    template <typename T>
    std::array<std::vector<T>, 3>
    lagrange(const std::vector<double> &s, const T &xi)
    {
      const unsigned int            m = s.size();
      std::array<std::vector<T>, 3> N;
      for (auto &n : N)
        n.assign(m, T(0.));
      for (unsigned int a = 0; a < m; ++a)
        {
          // the product over b != a of (xi - s_b) / (s_a - s_b), leaving out
          // the factors in 'skip'
          const auto product = [&](const unsigned int c, const unsigned int d) {
            T p = 1.;
            for (unsigned int b = 0; b < m; ++b)
              if (b != a && b != c && b != d)
                p = p * ((xi - s[b]) / (s[a] - s[b]));
            return p;
          };
          N[0][a] = product(a, a);
          for (unsigned int c = 0; c < m; ++c)
            if (c != a)
              {
                N[1][a] = N[1][a] + product(c, c) / (s[a] - s[c]);
                for (unsigned int d = 0; d < m; ++d)
                  if (d != a && d != c)
                    N[2][a] =
                      N[2][a] + product(c, d) / ((s[a] - s[c]) * (s[a] - s[d]));
              }
        }
      return N;
    }

    /** A point as dim coordinates of type T (double, or AD). */
    template <typename T, int dim>
    using Coordinates = std::array<T, dim>;

    /** A point of a face in its dim - 1 parameters. */
    template <typename T, int dim>
    using Parameters = std::array<T, dim - 1>;

    /**
     * A face's surface at a parameter point: x, its first derivatives
     * x_k = dx/dxi_k and second derivatives x_kl.
     */
    template <typename T, int dim>
    struct SurfaceDerivatives
    {
      /** the shape values N_a(xi) */
      std::vector<T>                                                N;
      Coordinates<T, dim>                                           x;
      std::array<Coordinates<T, dim>, dim - 1>                      d;
      std::array<std::array<Coordinates<T, dim>, dim - 1>, dim - 1> dd;
    };

    /**
     * The face x(xi) = sum_a N_a(xi) x_a at @p xi, with N_a the tensor
     * product of the 1D Lagrange polynomials of the nodes @p grid: node a
     * sits at the grid points index[a][0], index[a][1] (3D).
     */
    template <typename T, int dim>
    SurfaceDerivatives<T, dim>
    face_surface(const std::vector<double>                            &grid,
                 const std::vector<std::array<unsigned int, dim - 1>> &index,
                 const std::vector<Coordinates<T, dim>>               &x,
                 const Parameters<T, dim>                             &xi)
    {
      constexpr int                                 fd = dim - 1;
      std::array<std::array<std::vector<T>, 3>, fd> L;
      for (int k = 0; k < fd; ++k)
        L[k] = lagrange(grid, xi[k]);
      SurfaceDerivatives<T, dim> r;
      r.x.fill(T(0.));
      for (auto &dk : r.d)
        dk.fill(T(0.));
      for (auto &ddk : r.dd)
        for (auto &ddkl : ddk)
          ddkl.fill(T(0.));
      // the product over the directions of L[m][order[m]] at node a
      const auto product = [&](const unsigned int                  a,
                               const std::array<unsigned int, fd> &order) {
        T p = 1.;
        for (int m = 0; m < fd; ++m)
          p = p * L[m][order[m]][index[a][m]];
        return p;
      };
      r.N.resize(x.size());
      for (unsigned int a = 0; a < x.size(); ++a)
        {
          std::array<unsigned int, fd> order{};
          const T                      N = product(a, order);
          r.N[a]                         = N;
          std::array<T, fd>                 dN;
          std::array<std::array<T, fd>, fd> ddN;
          for (int k = 0; k < fd; ++k)
            {
              order.fill(0);
              ++order[k];
              dN[k] = product(a, order);
              for (int l = 0; l < fd; ++l)
                {
                  order.fill(0);
                  ++order[k];
                  ++order[l];
                  ddN[k][l] = product(a, order);
                }
            }
          for (int c = 0; c < dim; ++c)
            {
              r.x[c] += N * x[a][c];
              for (int k = 0; k < fd; ++k)
                {
                  r.d[k][c] += dN[k] * x[a][c];
                  for (int l = 0; l < fd; ++l)
                    r.dd[k][l][c] += ddN[k][l] * x[a][c];
                }
            }
        }
      return r;
    }

    /**
     * The Newton step delta with J delta = -f for the closest-point
     * projection of @p xs onto the face: f_k = (x_s - x) . x_k is zero at
     * the projection, J_kl = (x_s - x) . x_kl - x_k . x_l its derivative.
     * Returns false where J is not negative definite (no local minimum of
     * the distance near this point).
     */
    template <typename T, int dim>
    bool
    projection_step(const Coordinates<T, dim>        &xs,
                    const SurfaceDerivatives<T, dim> &r,
                    Parameters<T, dim>               &delta)
    {
      constexpr int                     fd = dim - 1;
      std::array<T, fd>                 f;
      std::array<std::array<T, fd>, fd> J;
      for (int k = 0; k < fd; ++k)
        {
          f[k] = 0.;
          for (int l = 0; l < fd; ++l)
            J[k][l] = 0.;
          for (int c = 0; c < dim; ++c)
            {
              const T d = xs[c] - r.x[c];
              f[k] += d * r.d[k][c];
              for (int l = 0; l < fd; ++l)
                J[k][l] += d * r.dd[k][l][c] - r.d[k][c] * r.d[l][c];
            }
        }
      if constexpr (fd == 1)
        {
          if (!(J[0][0] < 0))
            return false;
          delta[0] = -f[0] / J[0][0];
        }
      else
        {
          const T det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
          if (!(J[0][0] < 0) || !(det > 0))
            return false;
          delta[0] = -(J[1][1] * f[0] - J[0][1] * f[1]) / det;
          delta[1] = -(J[0][0] * f[1] - J[1][0] * f[0]) / det;
        }
      return true;
    }

    /**
     * The face's normal n at r, not normalised: n = R x_0 in 2D (R the
     * rotation by +90 degrees), x_0 x x_1 in 3D.
     */
    template <typename T, int dim>
    Coordinates<T, dim>
    normal_direction(const SurfaceDerivatives<T, dim> &r)
    {
      Coordinates<T, dim> n;
      if constexpr (dim == 2)
        {
          n[0] = -r.d[0][1];
          n[1] = r.d[0][0];
        }
      else
        for (int c = 0; c < dim; ++c)
          n[c] = r.d[0][(c + 1) % 3] * r.d[1][(c + 2) % 3] -
                 r.d[0][(c + 2) % 3] * r.d[1][(c + 1) % 3];
      return n;
    }

    /** sign n / |n|: the outward unit normal of a normal direction n. */
    template <typename T, int dim>
    Coordinates<T, dim>
    normalise(const double sign, Coordinates<T, dim> n)
    {
      using std::sqrt;
      T n2 = 0.;
      for (int c = 0; c < dim; ++c)
        n2 += n[c] * n[c];
      const T scale = sign / sqrt(n2);
      for (int c = 0; c < dim; ++c)
        n[c] = n[c] * scale;
      return n;
    }

    /** The outward unit normal sign n / |n| of the face at r. */
    template <typename T, int dim>
    Coordinates<T, dim>
    unit_normal(const double sign, const SurfaceDerivatives<T, dim> &r)
    {
      return normalise<T, dim>(sign, normal_direction<T, dim>(r));
    }

    /** The signed distance of @p xs from the face point r.x along the
     * outward unit normal @p n there. */
    template <typename T, int dim>
    T
    signed_gap(const Coordinates<T, dim>        &xs,
               const SurfaceDerivatives<T, dim> &r,
               const Coordinates<T, dim>        &n)
    {
      T gap = 0.;
      for (int c = 0; c < dim; ++c)
        gap += (xs[c] - r.x[c]) * n[c];
      return gap;
    }

    /**
     * The closest-point projection of @p xs onto the face with nodes at
     * @p x (Newton on the projection equation from the face's centre, to
     * a step below @p tolerance): false if it does not converge or leaves
     * the face, else its parameters in @p xi.
     */
    template <int dim>
    bool
    project(const std::vector<double>                            &grid,
            const std::vector<std::array<unsigned int, dim - 1>> &index,
            const std::vector<Coordinates<double, dim>>          &x,
            const Coordinates<double, dim>                       &xs,
            const double                                          tolerance,
            Parameters<double, dim>                              &xi)
    {
      xi.fill(0.5);
      bool converged = false, inside = true;
      for (unsigned int it = 0; it < 30 && !converged && inside; ++it)
        {
          Parameters<double, dim> step;
          if (!projection_step<double, dim>(
                xs, face_surface<double, dim>(grid, index, x, xi), step))
            break;
          converged = true;
          for (int k = 0; k < dim - 1; ++k)
            {
              xi[k] += step[k];
              converged = converged && std::abs(step[k]) < tolerance;
              inside    = inside && xi[k] > -0.5 && xi[k] < 1.5;
            }
        }
      return converged &&
             std::none_of(xi.begin(), xi.end(), [](const double t) {
               return t < -1e-12 || t > 1 + 1e-12;
             });
    }
  } // namespace

  template <int dim>
  ContactPair<dim>::ContactPair(const Mapping<dim>         &mapping,
                                const DoFHandler<dim>      &dof_handler,
                                const types::boundary_id    first,
                                const types::boundary_id    second,
                                const double                penalty_factor,
                                const double                modulus,
                                const unsigned int          n_points,
                                const bool                  self_contact,
                                const std::optional<double> mirror)
    : ContactPair(mapping,
                  dof_handler,
                  std::vector<types::boundary_id>{first},
                  std::vector<types::boundary_id>{second},
                  penalty_factor,
                  modulus,
                  n_points,
                  self_contact,
                  mirror)
  {}

  template <int dim>
  ContactPair<dim>::ContactPair(const Mapping<dim>    &mapping,
                                const DoFHandler<dim> &dof_handler,
                                const std::vector<types::boundary_id> &first,
                                const std::vector<types::boundary_id> &second,
                                const double                penalty_factor,
                                const double                modulus,
                                const unsigned int          n_points,
                                const bool                  self_contact,
                                const std::optional<double> mirror)
    : self_contact(self_contact)
    , mirror(mirror)
  {
    const auto in = [](const std::vector<types::boundary_id> &ids,
                       const types::boundary_id               id) {
      return std::find(ids.begin(), ids.end(), id) != ids.end();
    };
    // with a mirror, the second surface is the first's image
    const std::vector<types::boundary_id> others =
      mirror ? std::vector<types::boundary_id>() : second;
    const FiniteElement<dim> &fe = dof_handler.get_fe();
    FEFaceValues<dim>         fe_face(mapping,
                              fe,
                              QGauss<dim - 1>(n_points),
                              update_values | update_quadrature_points |
                                update_JxW_values);
    n_dofs = dof_handler.n_dofs();
    comm   = dof_handler.get_communicator();
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        {
          if (!cell->is_locally_owned() || !cell->face(f)->at_boundary())
            continue;
          const types::boundary_id id = cell->face(f)->boundary_id();
          if (!in(first, id) && !in(others, id))
            continue;
          cell->get_dof_indices(dofs);
          std::vector<unsigned int> on_face;
          for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
            if (fe.has_support_on_face(i, f))
              on_face.push_back(i);
          // the face's size: its length, or the root of its area
          const double h = std::pow(cell->face(f)->measure(), 1. / (dim - 1));
          const unsigned int surface = in(first, id) ? 0 : 1;
          // the face's quadrature points, kept out of the other surface
          const unsigned int own = faces.size(), first_point = points.size();
          fe_face.reinit(cell, f);
          for (const unsigned int q : fe_face.quadrature_point_indices())
            {
              SurfacePoint p;
              for (const unsigned int i : on_face)
                {
                  p.dofs.push_back(dofs[i]);
                  p.phi.push_back(fe_face.shape_value(i, q));
                  p.component.push_back(fe.system_to_component_index(i).first);
                }
              p.X        = fe_face.quadrature_point(q);
              p.weight   = fe_face.JxW(q);
              p.h        = h;
              p.penalty  = 0.5 * penalty_factor * modulus / h;
              p.surface  = surface;
              p.own_face = own;
              points.push_back(p);
            }
          // the face as the other surface's points see it: its nodes, each
          // at the unit cell's support point's coordinates along the face
          // (all but the face's normal direction f / 2)
          Face face;
          for (const unsigned int i : on_face)
            {
              const Point<dim> unit = fe.unit_support_point(i);
              const Point<dim> X =
                mapping.transform_unit_to_real_cell(cell, unit);
              auto node = std::find_if(face.X.begin(),
                                       face.X.end(),
                                       [&](const Point<dim> &Y) {
                                         return Y.distance(X) < 1e-12 * h;
                                       });
              if (node == face.X.end())
                {
                  std::array<unsigned int, dim - 1> index;
                  for (unsigned int d = 0, k = 0; d < dim; ++d)
                    if (d != f / 2)
                      {
                        auto g =
                          std::find_if(face.grid.begin(),
                                       face.grid.end(),
                                       [&](double t) {
                                         return std::abs(t - unit[d]) < 1e-12;
                                       });
                        if (g == face.grid.end())
                          {
                            face.grid.push_back(unit[d]);
                            g = face.grid.end() - 1;
                          }
                        index[k++] = g - face.grid.begin();
                      }
                  face.X.push_back(X);
                  face.dofs.emplace_back();
                  face.index.push_back(index);
                  node = face.X.end() - 1;
                }
              face.dofs[node - face.X.begin()]
                       [fe.system_to_component_index(i).first] = dofs[i];
            }
          face.surface = surface;
          // the sign that turns n_xi outward, from the reference face: a
          // point outside has a positive gap
          std::vector<Coordinates<double, dim>> X(face.X.size());
          for (unsigned int a = 0; a < face.X.size(); ++a)
            for (unsigned int c = 0; c < dim; ++c)
              X[a][c] = face.X[a][c];
          const Point<dim> outside = cell->face(f)->center() +
                                     (cell->face(f)->center() - cell->center());
          Coordinates<double, dim> xo;
          for (unsigned int c = 0; c < dim; ++c)
            xo[c] = outside[c];
          Parameters<double, dim> centre;
          centre.fill(0.5);
          const SurfaceDerivatives<double, dim> r =
            face_surface<double, dim>(face.grid, face.index, X, centre);
          face.sign =
            signed_gap<double, dim>(xo, r, unit_normal<double, dim>(1., r)) >
                0 ?
              1. :
              -1.;
          // each point's parameters on its own face, for its normal
          for (unsigned int k = first_point; self_contact && k < points.size();
               ++k)
            {
              Coordinates<double, dim> xs;
              for (unsigned int c = 0; c < dim; ++c)
                xs[c] = points[k].X[c];
              Parameters<double, dim> xi;
              const bool              found =
                project<dim>(face.grid, face.index, X, xs, 1e-12, xi);
              AssertThrow(found, ExcInternalError());
              std::copy(xi.begin(), xi.end(), points[k].xi_own.begin());
            }
          faces.push_back(face);
        }

    // every rank's faces: packed as the node count, then per node dim
    // DoFs, dim coordinates and dim - 1 grid indices, then the grid's size
    // and values, the sign and the surface
    std::vector<double> mine;
    for (const Face &face : faces)
      {
        mine.push_back(face.X.size());
        for (unsigned int a = 0; a < face.X.size(); ++a)
          {
            for (unsigned int c = 0; c < dim; ++c)
              mine.push_back(face.dofs[a][c]);
            for (unsigned int c = 0; c < dim; ++c)
              mine.push_back(face.X[a][c]);
            for (unsigned int k = 0; k < dim - 1; ++k)
              mine.push_back(face.index[a][k]);
          }
        mine.push_back(face.grid.size());
        mine.insert(mine.end(), face.grid.begin(), face.grid.end());
        mine.push_back(face.sign);
        mine.push_back(face.surface);
      }
    faces.clear();
    // this rank's faces follow those of the ranks before it
    const auto   all    = Utilities::MPI::all_gather(comm, mine);
    unsigned int offset = 0;
    for (unsigned int r = 0; r < all.size(); ++r)
      {
        if (r == Utilities::MPI::this_mpi_process(comm))
          offset = faces.size();
        const std::vector<double> &theirs = all[r];
        for (std::size_t k = 0; k < theirs.size();)
          {
            Face               face;
            const unsigned int m = theirs[k++];
            face.dofs.resize(m);
            face.X.resize(m);
            face.index.resize(m);
            for (unsigned int a = 0; a < m; ++a)
              {
                for (unsigned int c = 0; c < dim; ++c)
                  face.dofs[a][c] = types::global_dof_index(theirs[k++]);
                for (unsigned int c = 0; c < dim; ++c)
                  face.X[a][c] = theirs[k++];
                for (unsigned int d = 0; d < dim - 1; ++d)
                  face.index[a][d] = theirs[k++];
              }
            face.grid.resize(theirs[k++]);
            for (double &t : face.grid)
              t = theirs[k++];
            face.sign    = theirs[k++];
            face.surface = theirs[k++];
            for (const auto &node : face.dofs)
              surface_dofs.insert(surface_dofs.end(), node.begin(), node.end());
            faces.push_back(face);
          }
      }
    std::sort(surface_dofs.begin(), surface_dofs.end());
    surface_dofs.erase(std::unique(surface_dofs.begin(), surface_dofs.end()),
                       surface_dofs.end());
    for (SurfacePoint &p : points)
      p.own_face += offset;
    // the half model: the first surface's faces mirrored are the second
    // (the reflection turns a face's parametrisation round: its sign too)
    const auto on_plane = [&](const Point<dim> &X) {
      return std::abs(X[0] - *mirror) <=
             1e-10 * std::max(X.norm(), std::abs(*mirror));
    };
    if (mirror)
      for (std::size_t f = 0, n_first = faces.size(); f < n_first; ++f)
        {
          Face image = faces[f];
          for (Point<dim> &X : image.X)
            X[0] = 2 * *mirror - X[0];
          image.sign     = -image.sign;
          image.surface  = 1;
          image.mirrored = true;
          faces.push_back(image);
        }
    // the faces meeting at each node (named by its first DoF, and for a
    // mirrored node off the plane by that plus the number of DoFs), and
    // so the faces each face touches
    const auto node_name = [&](const Face &face, const unsigned int a) {
      return face.dofs[a][0] +
             (face.mirrored && !on_plane(face.X[a]) ? n_dofs : 0);
    };
    std::map<types::global_dof_index, std::vector<unsigned int>> at_node;
    for (unsigned int f = 0; f < faces.size(); ++f)
      for (unsigned int a = 0; a < faces[f].dofs.size(); ++a)
        at_node[node_name(faces[f], a)].push_back(f);
    for (Face &face : faces)
      {
        for (unsigned int a = 0; a < face.dofs.size(); ++a)
          {
            const auto &meeting = at_node[node_name(face, a)];
            face.touching.insert(face.touching.end(),
                                 meeting.begin(),
                                 meeting.end());
          }
        std::sort(face.touching.begin(), face.touching.end());
        face.touching.erase(std::unique(face.touching.begin(),
                                        face.touching.end()),
                            face.touching.end());
      }
    // 2D: each face's end nodes and the face of its own surface beyond
    // each (a corner of the surface; none at the surface's ends)
    if constexpr (dim == 2)
      for (unsigned int f = 0; f < faces.size(); ++f)
        for (unsigned int a = 0; a < faces[f].dofs.size(); ++a)
          {
            const double t = faces[f].grid[faces[f].index[a][0]];
            if (t != 0. && t != 1.)
              continue;
            for (const unsigned int g : at_node[node_name(faces[f], a)])
              if (g != f && faces[g].surface == faces[f].surface)
                for (unsigned int b = 0; b < faces[g].dofs.size(); ++b)
                  if (node_name(faces[g], b) == node_name(faces[f], a))
                    faces[f].corners.push_back({a, g, b});
          }
  }

  template <int dim>
  IndexSet
  ContactPair<dim>::surface_dof_set() const
  {
    IndexSet set(n_dofs);
    set.add_indices(surface_dofs.begin(), surface_dofs.end());
    set.compress();
    return set;
  }

  template <int dim>
  template <class VectorType>
  typename ContactPair<dim>::Nearest
  ContactPair<dim>::nearest_face(const SurfacePoint &p,
                                 const VectorType   &u,
                                 const bool          proximity) const
  {
    Nearest near;
    // the deformed point
    auto &xs = near.xs;
    for (unsigned int c = 0; c < dim; ++c)
      xs[c] = p.X[c];
    for (unsigned int k = 0; k < p.dofs.size(); ++k)
      xs[p.component[k]] += p.phi[k] * u[p.dofs[k]];
    // the round-off of its coordinates, eps max|x| (the projection's
    // tolerance below)
    for (unsigned int c = 0; c < dim; ++c)
      near.round_off = std::max(near.round_off, std::abs(xs[c]));
    near.round_off *= std::numeric_limits<double>::epsilon();
    const Face &own      = faces[p.own_face];
    const auto  deformed = [&](const Face &face) {
      std::vector<Coordinates<double, dim>> x(face.X.size());
      for (unsigned int a = 0; a < face.X.size(); ++a)
        for (unsigned int c = 0; c < dim; ++c)
          x[a][c] = face.X[a][c] + face.component_sign(c) * u[face.dofs[a][c]];
      return x;
    };
    // the point's own outward normal, against which a fold's faces are
    // measured (only with self contact)
    Coordinates<double, dim> n_own{};
    if (self_contact)
      {
        Parameters<double, dim> xi;
        std::copy(p.xi_own.begin(), p.xi_own.end(), xi.begin());
        n_own = unit_normal<double, dim>(
          own.sign,
          face_surface<double, dim>(own.grid, own.index, deformed(own), xi));
      }
    // A point whose projection leaves a face may lie inside a concave
    // corner of the other surface (2D): behind the tangents of both faces
    // at their shared end node and beyond the node along both, where
    // neither face has its foot and the node is the nearest point of
    // both.  Its gap is minus its distance to the node: where the point
    // leaves a face's range, the gap along the face's normal is that
    // distance too, so that the gap, and the penalty force, stay
    // continuous as a point passes the corner.  A convex corner needs no
    // such rule (a point inside it has a foot on both faces), and at a
    // straight one no point is beyond both faces.
    const auto at_corner = [&](const Face &face,
                               const std::vector<Coordinates<double, dim>> &x) {
      for (const typename Face::Corner &corner : face.corners)
        {
          const Face &other = faces[corner.other_face];
          const std::vector<Coordinates<double, dim>> y = deformed(other);
          // behind the face's tangent line at the node, and beyond the
          // node along it (the node is the face's nearest point)
          const auto beyond_and_behind =
            [&](const Face                                  &g,
                const std::vector<Coordinates<double, dim>> &z,
                const unsigned int                           node) {
              Parameters<double, dim> end;
              for (int k = 0; k < dim - 1; ++k)
                end[k] = g.grid[g.index[node][k]];
              const SurfaceDerivatives<double, dim> r =
                face_surface<double, dim>(g.grid, g.index, z, end);
              double along = 0;
              for (unsigned int c = 0; c < dim; ++c)
                along += (xs[c] - r.x[c]) * r.d[0][c];
              return (end[0] > 0.5 ? along : -along) > 0 &&
                     signed_gap<double, dim>(
                       xs, r, unit_normal<double, dim>(g.sign, r)) < 0;
            };
          if (!beyond_and_behind(face, x, corner.node) ||
              !beyond_and_behind(other, y, corner.other_node))
            continue;
          double r2 = 0;
          for (unsigned int c = 0; c < dim; ++c)
            r2 += (xs[c] - x[corner.node][c]) * (xs[c] - x[corner.node][c]);
          const double r = std::sqrt(r2);
          if (near.face == nullptr || r < std::abs(near.gap))
            {
              near.face   = &face;
              near.gap    = -r;
              near.corner = corner.node;
              for (int k = 0; k < dim - 1; ++k)
                near.xi[k] = face.grid[face.index[corner.node][k]];
            }
        }
    };
    // its closest-point projection onto each face it may meet, the
    // nearest one kept
    for (unsigned int f = 0; f < faces.size(); ++f)
      {
        const Face &face = faces[f];
        const bool  touching =
          std::binary_search(own.touching.begin(), own.touching.end(), f);
        const bool fold = face.surface == p.surface;
        // its own surface only across a fold, never the faces beside its
        // own; for the proximity of closest_approach() not the faces that
        // meet its own at a node of both surfaces either (the apex)
        if ((fold && (!self_contact || touching)) || (proximity && touching))
          continue;
        const std::vector<Coordinates<double, dim>> x = deformed(face);
        const unsigned int                          m = x.size();
        Coordinates<double, dim>                    lo, hi;
        lo.fill(std::numeric_limits<double>::max());
        hi.fill(-std::numeric_limits<double>::max());
        for (unsigned int a = 0; a < m; ++a)
          for (unsigned int c = 0; c < dim; ++c)
            {
              lo[c] = std::min(lo[c], x[a][c]);
              hi[c] = std::max(hi[c], x[a][c]);
            }
        // a face farther from the point than p.h (beyond the bulge of a
        // curved face over its nodes' box) would not put it in contact
        // even as the nearest face, so that skipping it changes nothing
        double outside2 = 0, diagonal2 = 0;
        for (unsigned int c = 0; c < dim; ++c)
          {
            const double e = std::max({lo[c] - xs[c], xs[c] - hi[c], 0.});
            outside2 += e * e;
            diagonal2 += (hi[c] - lo[c]) * (hi[c] - lo[c]);
          }
        const double reach = p.h + 0.5 * std::sqrt(diagonal2);
        if (outside2 > reach * reach)
          continue;
        // Converged when the step is below the round-off of xi: the
        // coordinates' own round-off over the face's size (1e-13 for a
        // 40 um face 5 cm from the origin; a fixed 1e-14 was out of reach
        // there, so that a point in contact dropped out of it between
        // Newton iterations, at random).  The AD step of assemble(), one
        // more Newton step, makes xi exact to its square.
        const double xi_tolerance =
          std::max(1e-14, 1e3 * near.round_off / std::sqrt(diagonal2));
        Parameters<double, dim> xi;
        if (!project<dim>(face.grid, face.index, x, xs, xi_tolerance, xi))
          {
            // no foot on the face: a point inside a concave corner of the
            // other surface, where its nearest point is the corner node
            if (!fold)
              at_corner(face, x);
            continue;
          }
        const SurfaceDerivatives<double, dim> r =
          face_surface<double, dim>(face.grid, face.index, x, xi);
        // A face folded onto itself has no normal at the fold: its
        // tangent vanishes there (the tip of a crease pressed onto the
        // other flank, which refinement to a micrometre at a bite end
        // resolves).  The nearest point of such a face is the fold
        // itself; the point is then left to the faces beside it.
        const Coordinates<double, dim> n  = normal_direction<double, dim>(r);
        double                         n2 = 0;
        for (unsigned int c = 0; c < dim; ++c)
          n2 += n[c] * n[c];
        const double degenerate = 1e-8 * std::pow(diagonal2, 0.5 * (dim - 1));
        if (!(n2 > degenerate * degenerate))
          continue;
        const Coordinates<double, dim> normal =
          normalise<double, dim>(face.sign, n);
        // Across a fold the two parts face each other: their normals
        // within 45 degrees of opposite.  A wedge of the tissue (the beak
        // a tie pulls at a bite end) has points behind the line of its
        // other side too, but there the normals open by 180 degrees less
        // the wedge's angle: only a wedge sharper than 45 degrees is
        // taken for a fold (see the class documentation).
        if (fold)
          {
            double cosine = 0;
            for (unsigned int c = 0; c < dim; ++c)
              cosine += normal[c] * n_own[c];
            if (!(cosine < -std::sqrt(0.5)))
              continue;
          }
        const double g = signed_gap<double, dim>(xs, r, normal);
        if (near.face == nullptr || std::abs(g) < std::abs(near.gap))
          {
            near.face   = &face;
            near.gap    = g;
            near.corner = Nearest::no_corner;
            std::copy(xi.begin(), xi.end(), near.xi.begin());
          }
      }
    return near;
  }

  template <int dim>
  template <class VectorType>
  double
  ContactPair<dim>::closest_approach(const VectorType &u) const
  {
    double closest = std::numeric_limits<double>::infinity();
    for (const SurfacePoint &p : points)
      if (const Nearest near = nearest_face(p, u, true); near.face != nullptr)
        closest = std::min(closest, near.gap / p.h);
    return Utilities::MPI::min(closest, comm);
  }

  template <int dim>
  template <class MatrixType, class VectorType>
  ContactSummary<dim>
  ContactPair<dim>::assemble(const VectorType                &u,
                             const AffineConstraints<double> &constraints,
                             const bool                     with_tangent_wanted,
                             const bool                     with_residual,
                             MatrixType                    &tangent,
                             VectorType                    &rhs,
                             VectorType                    &internal_force,
                             const std::vector<VectorType> *lifts,
                             std::vector<VectorType>       *loads,
                             const bool                     convex,
                             const FacePairs               *pattern) const
  {
    Assert(lifts == nullptr || (with_tangent_wanted && loads != nullptr &&
                                loads->size() == lifts->size()),
           dealii::ExcInternalError());
    Assert(!with_tangent_wanted ||
             (pattern != nullptr && pattern->size() == faces.size()),
           dealii::ExcInternalError());
    using AD1 = Sacado::Fad::DFad<double>;
    ContactSummary<dim> summary;

    for (const SurfacePoint &p : points)
      {
        const Nearest near = nearest_face(p, u, false);
        const double  gap = near.gap, round_off = near.round_off;
        const Face   *nearest = near.face;
        const auto   &xs      = near.xs;
        // in contact: inside the other body by more than the gap's
        // round-off, but not deeper than a face (a point far behind the
        // surface belongs to another part).  A point that only touches
        // (the flanks pressed onto each other on the mirror line, gaps of
        // a few eps |x|) carries no force; counted, it made the number of
        // points in contact depend on the machine's round-off.
        if (nearest == nullptr || !(gap < -10 * round_off) || -gap > p.h)
          continue;
        // its tangent only where the pattern couples the two faces
        bool with_tangent = with_tangent_wanted;
        if (with_tangent)
          {
            const auto        &paired = (*pattern)[p.own_face];
            const unsigned int other  = nearest - faces.data();
            with_tangent =
              std::binary_search(paired.begin(), paired.end(), other);
            if (!with_tangent)
              ++summary.outside_pattern;
          }

        // local DoFs: the point's face's, then the other face's nodes' (a
        // node may be both, at the apex).  The energy depends on the
        // point's face only through the deformed point x_s, linear in its
        // DoFs, so that AD runs over the dim + m dim coordinates of x_s and
        // the other face's nodes, and each DoF k maps to a variable var[k]
        // with the factor dx/du_k
        std::vector<types::global_dof_index> local = p.dofs;
        for (const auto &node : nearest->dofs)
          local.insert(local.end(), node.begin(), node.end());
        const unsigned int        n_s = p.dofs.size(), n = local.size();
        const unsigned int        m = nearest->X.size(), n_v = dim + m * dim;
        std::vector<unsigned int> var(n);
        std::vector<double>       factor(n, 1.);
        for (unsigned int k = 0; k < n; ++k)
          if (k < n_s)
            {
              var[k]    = p.component[k];
              factor[k] = p.phi[k];
            }
          else
            {
              var[k]    = dim + (k - n_s);
              factor[k] = nearest->component_sign((k - n_s) % dim);
            }
        // The gradient of g is analytic: with xi held (g is stationary in
        // it) and x_s - x parallel to n (so that the change of n drops
        // out), dg/dx_s = n and dg/dx_a = -N_a(xi) n for n the unit normal
        // times its sign.  Its derivatives, the Hessian of g, come from
        // forward AD through xi(v), which one Newton step from the
        // converged projection gives with exact first derivatives.
        Coordinates<AD1, dim> xs_ad;
        for (unsigned int c = 0; c < dim; ++c)
          xs_ad[c] = AD1(n_v, c, xs[c]);
        std::vector<Coordinates<AD1, dim>> x(m);
        for (unsigned int a = 0; a < m; ++a)
          for (unsigned int c = 0; c < dim; ++c)
            {
              const unsigned int j = dim + a * dim + c;
              x[a][c]              = AD1(n_v,
                            j,
                            nearest->X[a][c] + nearest->component_sign(c) *
                                                 u[nearest->dofs[a][c]]);
            }
        std::vector<AD1> grad_g(n_v, AD1(n_v, 0.));
        if (near.corner != Nearest::no_corner)
          {
            // inside a concave corner of the other surface: g = -|x_s -
            // x_a|, the distance to the corner node a
            Coordinates<AD1, dim> d;
            AD1                   r2 = 0.;
            for (unsigned int c = 0; c < dim; ++c)
              {
                d[c] = xs_ad[c] - x[near.corner][c];
                r2 += d[c] * d[c];
              }
            const AD1 r = std::sqrt(r2);
            for (unsigned int c = 0; c < dim; ++c)
              {
                grad_g[c]                           = -d[c] / r;
                grad_g[dim + near.corner * dim + c] = d[c] / r;
              }
          }
        else
          {
            Parameters<AD1, dim> xi;
            for (int k = 0; k < dim - 1; ++k)
              xi[k] = near.xi[k];
            {
              Parameters<AD1, dim> step;
              projection_step<AD1, dim>(
                xs_ad,
                face_surface<AD1, dim>(nearest->grid, nearest->index, x, xi),
                step);
              for (int k = 0; k < dim - 1; ++k)
                xi[k] = xi[k] + step[k];
            }
            const SurfaceDerivatives<AD1, dim> r =
              face_surface<AD1, dim>(nearest->grid, nearest->index, x, xi);
            const Coordinates<AD1, dim> normal =
              unit_normal<AD1, dim>(nearest->sign, r);
            // one Newton step from a converged projection stays on a face
            // with a normal there; a fold reached only by round-off is left
            // out
            if (std::any_of(normal.begin(), normal.end(), [](const AD1 &n_c) {
                  return !std::isfinite(n_c.val());
                }))
              continue;
            for (unsigned int c = 0; c < dim; ++c)
              {
                grad_g[c] = normal[c];
                for (unsigned int a = 0; a < m; ++a)
                  grad_g[dim + a * dim + c] = -r.N[a] * normal[c];
              }
          }
        const double k_w = p.penalty * p.weight;

        // merge repeated DoFs
        std::vector<types::global_dof_index> dofs;
        std::vector<unsigned int>            slot(n);
        for (unsigned int k = 0; k < n; ++k)
          {
            const auto it = std::find(dofs.begin(), dofs.end(), local[k]);
            slot[k]       = it - dofs.begin();
            if (it == dofs.end())
              dofs.push_back(local[k]);
          }
        Vector<double>     force(dofs.size()), local_rhs(dofs.size());
        FullMatrix<double> matrix(dofs.size(), dofs.size());
        // the point's penalty Hessian in its coordinates (symmetrised: the
        // AD derivative of the analytic gradient is symmetric to round-off)
        FullMatrix<double> hessian(n_v, n_v);
        for (unsigned int k = 0; with_tangent && k < n_v; ++k)
          for (unsigned int j = 0; j < n_v; ++j)
            hessian(k, j) =
              k_w * (grad_g[k].val() * grad_g[j].val() +
                     0.5 * gap * (grad_g[k].dx(j) + grad_g[j].dx(k)));
        if (with_tangent && convex)
          {
            // its negative eigenvalues left out
            LAPACKFullMatrix<double> h(n_v, n_v);
            h = hessian;
            Vector<double>     lambda;
            FullMatrix<double> v;
            h.compute_eigenvalues_symmetric(
              -std::numeric_limits<double>::max(), 0, 0, lambda, v);
            for (unsigned int e = 0; e < lambda.size(); ++e)
              for (unsigned int k = 0; k < n_v; ++k)
                for (unsigned int j = 0; j < n_v; ++j)
                  hessian(k, j) -= lambda[e] * v(k, e) * v(j, e);
          }
        for (unsigned int k = 0; k < n; ++k)
          {
            const double f_k = factor[k] * k_w * gap * grad_g[var[k]].val();
            force[slot[k]] += f_k;
            // the force the contact exerts on each surface (on a node of a
            // mirrored face: f_k times the sign of the DoF)
            const unsigned int c  = var[k] % dim;
            const unsigned int on = k < n_s ? p.surface : nearest->surface;
            (on == 0 ? summary.on_first : summary.on_second)[c] -=
              k < n_s ? f_k : f_k * factor[k];
            if (with_tangent)
              for (unsigned int j = 0; j < n; ++j)
                matrix(slot[k], slot[j]) +=
                  factor[k] * factor[j] * hessian(var[k], var[j]);
          }
        internal_force.add(dofs, force);
        for (unsigned int k = 0; k < dofs.size(); ++k)
          local_rhs[k] = with_residual ? -force[k] : 0.0;
        if (with_tangent)
          constraints.distribute_local_to_global(
            matrix, local_rhs, dofs, tangent, rhs);
        else
          constraints.distribute_local_to_global(local_rhs, dofs, rhs);
        for (unsigned int l = 0; lifts != nullptr && l < lifts->size(); ++l)
          {
            Vector<double> lift(dofs.size()), load(dofs.size());
            for (unsigned int k = 0; k < dofs.size(); ++k)
              lift[k] = (*lifts)[l](dofs[k]);
            matrix.vmult(load, lift);
            load *= -1;
            constraints.distribute_local_to_global(load, dofs, (*loads)[l]);
          }

        summary.energy += 0.5 * k_w * gap * gap;
        summary.max_penetration = std::max(summary.max_penetration, -gap);
        summary.max_relative_penetration =
          std::max(summary.max_relative_penetration, -gap / p.h);
        ++summary.active_points;
        if (nearest->surface == p.surface)
          ++summary.fold_points;
      }
    summary.energy    = Utilities::MPI::sum(summary.energy, comm);
    summary.on_first  = Utilities::MPI::sum(summary.on_first, comm);
    summary.on_second = Utilities::MPI::sum(summary.on_second, comm);
    if (mirror)
      {
        // the force on the flank: its own points' and, through the mirror,
        // the image of the force on its image; the image's the image of it
        Tensor<1, dim> reflected = summary.on_second;
        reflected[0]             = -reflected[0];
        summary.on_first += reflected;
        summary.on_second    = summary.on_first;
        summary.on_second[0] = -summary.on_second[0];
      }
    summary.max_penetration =
      Utilities::MPI::max(summary.max_penetration, comm);
    summary.max_relative_penetration =
      Utilities::MPI::max(summary.max_relative_penetration, comm);
    summary.active_points = Utilities::MPI::sum(summary.active_points, comm);
    summary.fold_points   = Utilities::MPI::sum(summary.fold_points, comm);
    summary.outside_pattern =
      Utilities::MPI::sum(summary.outside_pattern, comm);
    return summary;
  }

  template class ContactPair<2>;
  template class ContactPair<3>;
#define SUTURE_INSTANTIATE(dim, LA)                        \
  template ContactSummary<dim> ContactPair<dim>::assemble( \
    const LA::Vector &,                                    \
    const AffineConstraints<double> &,                     \
    const bool,                                            \
    const bool,                                            \
    LA::Matrix &,                                          \
    LA::Vector &,                                          \
    LA::Vector &,                                          \
    const std::vector<LA::Vector> *,                       \
    std::vector<LA::Vector> *,                             \
    const bool,                                            \
    const FacePairs *) const;                              \
  template double ContactPair<dim>::closest_approach(const LA::Vector &) const;
  SUTURE_INSTANTIATE(2, SerialAlgebra)
  SUTURE_INSTANTIATE(3, SerialAlgebra)
  SUTURE_INSTANTIATE(2, DistributedAlgebra)
  SUTURE_INSTANTIATE(3, DistributedAlgebra)
#undef SUTURE_INSTANTIATE
} // namespace Suture
