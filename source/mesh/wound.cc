#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>
#include <deal.II/grid/manifold.h>

#include <suture/input/parameters.h>
#include <suture/mesh/geometry.h>
#include <suture/mesh/wound.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  // ------------------------------------------------------------ WoundFaces
  WoundFaces::WoundFaces(const std::vector<Point<2>> &left,
                         const std::vector<Point<2>> &right,
                         const std::vector<double>   &site_fractions,
                         const double                 site_spacing,
                         const double                 tolerance,
                         const std::vector<double>   &right_site_fractions)
    : faces{{left, right}}
    , fractions(site_fractions)
    , right_fractions(right_site_fractions)
    , spacing(site_spacing)
    , tol(tolerance)
  {
    for (unsigned int f = 0; f < 2; ++f)
      {
        AssertThrow(faces[f].size() >= 2,
                    ExcMessage("a wound face needs two points"));
        arc[f].assign(1, 0.0);
        for (std::size_t i = 1; i < faces[f].size(); ++i)
          arc[f].push_back(arc[f].back() +
                           faces[f][i].distance(faces[f][i - 1]));
      }
  }

  unsigned int
  WoundFaces::n_sites() const
  {
    return fractions.size();
  }

  double
  WoundFaces::length(const Flank flank) const
  {
    return arc[int(flank)].back();
  }

  Point<2>
  WoundFaces::at(const Flank flank, const double s) const
  {
    const auto &p = faces[int(flank)];
    const auto &a = arc[int(flank)];
    if (s <= 0)
      return p.front();
    if (s >= a.back())
      return p.back();
    const std::size_t i =
      std::upper_bound(a.begin(), a.end(), s) - a.begin(); // a[i-1] <= s
    const double t = (s - a[i - 1]) / (a[i] - a[i - 1]);
    return p[i - 1] + t * (p[i] - p[i - 1]);
  }

  double
  WoundFaces::arc_length(const Flank     flank,
                         const Point<2> &x,
                         double         *distance) const
  {
    const auto &p    = faces[int(flank)];
    const auto &a    = arc[int(flank)];
    double      best = std::numeric_limits<double>::max(), s = 0;
    for (std::size_t i = 1; i < p.size(); ++i)
      {
        const Tensor<1, 2> e  = p[i] - p[i - 1];
        const double       ee = e * e;
        const double       t =
          ee > 0 ? std::clamp((x - p[i - 1]) * e / ee, 0.0, 1.0) : 0.0;
        const double d = x.distance(p[i - 1] + t * e);
        if (d < best)
          {
            best = d;
            s    = a[i - 1] + t * (a[i] - a[i - 1]);
          }
      }
    if (distance != nullptr)
      *distance = best;
    return s;
  }

  double
  WoundFaces::site_arc_length(const Flank flank, const unsigned int k) const
  {
    Assert(k >= 1 && k <= n_sites(), ExcIndexRange(k, 1, n_sites() + 1));
    const bool own = flank == Flank::right && !right_fractions.empty();
    return (own ? right_fractions : fractions)[k - 1] * length(flank);
  }

  Point<2>
  WoundFaces::site(const Flank flank, const unsigned int k) const
  {
    return at(flank, site_arc_length(flank, k));
  }

  Point<2>
  WoundFaces::partner(const double s_left) const
  {
    return at(Flank::right,
              s_left / length(Flank::left) * length(Flank::right));
  }

  Point<2>
  WoundFaces::partner(const unsigned int k, const double s_left) const
  {
    if (right_fractions.empty())
      return partner(s_left);
    return at(Flank::right,
              site_arc_length(Flank::right, k) +
                (s_left - site_arc_length(Flank::left, k)) /
                  length(Flank::left) * length(Flank::right));
  }

  Point<2>
  WoundFaces::start(const Flank flank) const
  {
    return faces[int(flank)].front();
  }

  Point<2>
  WoundFaces::end(const Flank flank) const
  {
    return faces[int(flank)].back();
  }

  double
  WoundFaces::site_spacing() const
  {
    return spacing;
  }

  Tensor<1, 2>
  WoundFaces::across() const
  {
    Tensor<1, 2> sum;
    for (unsigned int k = 1; k <= n_sites(); ++k)
      sum += site(Flank::right, k) - site(Flank::left, k);
    if (sum.norm() == 0)
      return Tensor<1, 2>({1., 0.});
    return sum / sum.norm();
  }

  double
  WoundFaces::tolerance() const
  {
    return tol;
  }

  // ------------------------------------------------------ boundary chains
  namespace
  {
    /** Points per segment of a curved face's polyline (its chord's
     * sagitta over 64^2 = 4096: far below the sagitta of the mesh's own
     * chords after six refinements). */
    constexpr unsigned int curve_samples = 64;
  } // namespace

  template <int dim>
  std::vector<Point<2>>
  boundary_polyline(const Triangulation<dim> &tria,
                    const types::boundary_id  id,
                    const std::string        &name)
  {
    // the segments, as pairs of vertex indices, and their manifolds
    std::vector<std::pair<unsigned int, unsigned int>> segments;
    std::vector<types::manifold_id>                    manifolds;
    for (const auto &cell : tria.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary() && face->boundary_id() == id)
          {
            if constexpr (dim == 2)
              {
                segments.emplace_back(face->vertex_index(0),
                                      face->vertex_index(1));
                manifolds.push_back(face->manifold_id());
              }
            else
              for (unsigned int l = 0; l < face->n_lines(); ++l)
                {
                  const auto line = face->line(l);
                  if (std::abs(line->vertex(0)[dim - 1]) < 1e-12 &&
                      std::abs(line->vertex(1)[dim - 1]) < 1e-12)
                    {
                      segments.emplace_back(line->vertex_index(0),
                                            line->vertex_index(1));
                      manifolds.push_back(line->manifold_id());
                    }
                }
          }
    const std::string group = "the boundary group '" + name + "'";
    if (segments.empty())
      throw InputError(group + (dim == 2 ? " has no faces in the mesh" :
                                           " has no edges on the skin "
                                           "surface z = 0: a wound face "
                                           "of a 3D mesh must reach it"));
    std::map<unsigned int, std::vector<std::size_t>> at_vertex;
    for (std::size_t s = 0; s < segments.size(); ++s)
      {
        at_vertex[segments[s].first].push_back(s);
        at_vertex[segments[s].second].push_back(s);
      }
    const auto where = [&](const unsigned int v) {
      const Point<dim> &x = tria.get_vertices()[v];
      return "(" + Utilities::to_string(x[0]) + ", " +
             Utilities::to_string(x[1]) + ")";
    };
    std::vector<unsigned int> ends;
    for (const auto &[v, s] : at_vertex)
      {
        if (s.size() > 2)
          throw InputError(group + " branches at " + where(v) +
                           ": a wound face must be one curve");
        if (s.size() == 1)
          ends.push_back(v);
      }
    if (ends.empty())
      throw InputError(group +
                       " is a closed curve: a wound face must have two ends "
                       "(split a closed wound into its two faces)");
    if (ends.size() > 2)
      throw InputError(group + " is in " + std::to_string(ends.size() / 2) +
                       " pieces (ends at " + where(ends[0]) + ", " +
                       where(ends[1]) + ", " + where(ends[2]) +
                       "...): a wound face must be one curve");

    std::vector<Point<2>> out;
    std::vector<bool>     used(segments.size(), false);
    unsigned int          v = ends[0];
    for (;;)
      {
        const Point<dim> &x = tria.get_vertices()[v];
        out.emplace_back(x[0], x[1]);
        std::size_t next = segments.size();
        for (const std::size_t s : at_vertex[v])
          if (!used[s])
            next = s;
        if (next == segments.size())
          break;
        used[next]           = true;
        const unsigned int w = segments[next].first == v ?
                                 segments[next].second :
                                 segments[next].first;
        // a curved face (cad_manifold.h): its curve, not the chord
        if (manifolds[next] != numbers::flat_manifold_id)
          for (unsigned int i = 1; i < curve_samples; ++i)
            {
              const Point<dim> y =
                tria.get_manifold(manifolds[next])
                  .get_intermediate_point(x,
                                          tria.get_vertices()[w],
                                          double(i) / curve_samples);
              out.emplace_back(y[0], y[1]);
            }
        v = w;
      }
    if (std::count(used.begin(), used.end(), false) > 0)
      throw InputError(group +
                       " is in more than one piece: a wound face must be one "
                       "curve");
    return out;
  }

  // ---------------------------------------------------------- the scene's
  namespace
  {
    /** Orient @p left and @p right to start at their nearest ends (within
     * @p tol, the one whose left end has the smaller x, then y). */
    void
    orient(std::vector<Point<2>> &left,
           std::vector<Point<2>> &right,
           const double           tol)
    {
      const auto end = [](const std::vector<Point<2>> &face, const int last) {
        return last ? face.back() : face.front();
      };
      double best = std::numeric_limits<double>::max();
      int    pick = 0;
      for (int c = 0; c < 4; ++c)
        {
          const Point<2> a = end(left, c & 1), q = end(left, pick & 1);
          const double   d = a.distance(end(right, c & 2));
          if (d < best - tol ||
              (d <= best + tol &&
               (a[0] < q[0] - tol || (a[0] <= q[0] + tol && a[1] < q[1]))))
            {
              best = d;
              pick = c;
            }
        }
      if (pick & 1)
        std::reverse(left.begin(), left.end());
      if (pick & 2)
        std::reverse(right.begin(), right.end());
    }
  } // namespace

  template <int dim>
  std::vector<WoundFaces>
  make_wound_faces(const Parameters::AllParameters &p,
                   const Triangulation<dim>        &coarse)
  {
    const auto &s = p.stitches;
    if (p.mesh.generator != Parameters::MeshGenerator::file)
      {
        // the V: straight flanks from the apex, sites at k / n
        return {VWound(p.geometry, s.n_sites).faces()};
      }
    std::vector<WoundFaces> wounds; // none: a scene of loads alone
    for (unsigned int w = 0; w < p.scene.n_wounds(); ++w)
      {
        const std::string    &left_name = p.scene.left_faces[w];
        std::vector<Point<2>> left =
          boundary_polyline(coarse,
                            BoundaryIds::wound_face(w, false),
                            left_name);
        std::vector<Point<2>> right =
          boundary_polyline(coarse,
                            BoundaryIds::wound_face(w, true),
                            p.scene.right_faces[w]);
        double size = 0;
        for (const auto &v : coarse.get_vertices())
          for (const auto &x : {left.front(), left.back()})
            size = std::max(size, Point<2>(v[0], v[1]).distance(x));
        const double tol = 1e-9 * size;
        orient(left, right, tol);

        const WoundFaces shape(left, right, {}, 0, tol);
        // the arc-length fractions of wound w's points of @p points (an
        // entry of the Scene section) on a face; throws for one off it
        const auto fractions_of =
          [&](const std::vector<std::pair<double, double>> &points,
              const std::string                            &entry,
              const Flank                                   flank) {
            const bool          is_left = flank == Flank::left;
            std::vector<double> out;
            for (unsigned int k = w * s.n_sites;
                 k < (w + 1) * s.n_sites && !points.empty();
                 ++k)
              {
                const Point<2> x(points[k].first, points[k].second);
                double         off;
                const double   a = shape.arc_length(flank, x, &off);
                if (off > 1e-6 * shape.length(flank))
                  {
                    std::ostringstream m;
                    m << "parameter 'Scene/" << entry << "': point " << k + 1
                      << " (" << x[0] << ", " << x[1]
                      << ") is not on the wound face '"
                      << (is_left ? left_name : p.scene.right_faces[w])
                      << "' (it lies " << off
                      << " m from it, beyond 1e-6 of the face's length "
                      << shape.length(flank) << " m); give each stitch's "
                      << (is_left ? "entry point on the left" :
                                    "exit point on the right")
                      << " face"
                      << (p.scene.n_wounds() > 1 ?
                            " of its wound, wound by wound" :
                            "");
                    throw InputError(m.str());
                  }
                out.push_back(a / shape.length(flank));
              }
            return out;
          };
        std::vector<double> fractions =
          p.scene.stitch_points.empty() ?
            s.fractions() :
            fractions_of(p.scene.stitch_points, "Stitch points", Flank::left);
        const std::vector<double> right_fractions =
          fractions_of(p.scene.partner_points, "Partner points", Flank::right);
        if (s.bite_width > 0 && s.bite_width < 1e-6 * shape.length(Flank::left))
          {
            std::ostringstream m;
            m << "parameter 'Stitches/Bite width' = " << s.bite_width
              << " is not allowed: it must be 0 (single node pairs) or at "
                 "least 1e-6 x the length of the wound face '"
              << left_name << "' = " << 1e-6 * shape.length(Flank::left)
              << " m: no mesh face is that narrow, and Newton cannot "
                 "converge on a bite it cannot resolve";
            throw InputError(m.str());
          }
        // two sites at one point are one stitch tied twice: say so (before
        // the bite width is measured against their spacing, 0)
        for (unsigned int k = 0; k < fractions.size(); ++k)
          for (unsigned int j = k + 1; j < fractions.size(); ++j)
            if (std::abs(fractions[k] - fractions[j]) *
                  shape.length(Flank::left) <=
                tol)
              {
                std::ostringstream m;
                const bool         points = !p.scene.stitch_points.empty();
                const unsigned int first  = w * s.n_sites;
                m << "parameter '"
                  << (points ? "Scene/Stitch points" :
                               "Stitches/Site fractions")
                  << "': sites " << k + 1 << " and " << j + 1;
                if (points)
                  m << " coincide at ("
                    << p.scene.stitch_points[first + k].first << ", "
                    << p.scene.stitch_points[first + k].second << ")";
                else
                  m << " coincide (at the fraction " << fractions[k]
                    << " of the face)";
                m << (p.scene.n_wounds() > 1 ?
                        " on wound " + std::to_string(w + 1) :
                        std::string())
                  << "; each stitch needs a site of its own";
                throw InputError(m.str());
              }
        // the smallest gap between neighbouring sites, or from the start to
        // the first (as the V's row spacing d / n)
        std::vector<double> sorted = fractions;
        sorted.push_back(0);
        std::sort(sorted.begin(), sorted.end());
        double spacing = 1;
        for (std::size_t k = 1; k < sorted.size(); ++k)
          spacing = std::min(spacing, sorted[k] - sorted[k - 1]);
        spacing *= shape.length(Flank::left);
        wounds.emplace_back(
          left, right, fractions, spacing, tol, right_fractions);
      }
    return wounds;
  }

  template std::vector<Point<2>>
  boundary_polyline(const Triangulation<2> &,
                    const types::boundary_id,
                    const std::string &);
  template std::vector<Point<2>>
  boundary_polyline(const Triangulation<3> &,
                    const types::boundary_id,
                    const std::string &);
  template std::vector<WoundFaces>
  make_wound_faces(const Parameters::AllParameters &, const Triangulation<2> &);
  template std::vector<WoundFaces>
  make_wound_faces(const Parameters::AllParameters &, const Triangulation<3> &);
} // namespace Suture
