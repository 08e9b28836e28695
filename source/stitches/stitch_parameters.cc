
#include <deal.II/base/utilities.h>

#include <suture/input/parameter_checks.h>
#include <suture/stitches/stitch_parameters.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  namespace Parameters
  {
    std::vector<unsigned int>
    Stitches::sequence() const
    {
      std::vector<unsigned int> s;
      switch (order)
        {
          case InsertionOrder::bottom_up:
            for (unsigned int k = 1; k <= n_inserted; ++k)
              s.push_back(k);
            break;
          case InsertionOrder::top_down:
            for (unsigned int k = n_inserted; k >= 1; --k)
              s.push_back(k);
            break;
          case InsertionOrder::centre_out:
            {
              const int m = n_inserted, mid = (m + 1) / 2;
              for (int d = 0; int(s.size()) < m; ++d)
                {
                  if (d == 0)
                    s.push_back(mid);
                  else
                    {
                      if (mid + d <= m)
                        s.push_back(mid + d);
                      if (mid - d >= 1)
                        s.push_back(mid - d);
                    }
                }
              break;
            }
          case InsertionOrder::custom:
            s = custom_order;
            break;
        }
      return s;
    }

    std::vector<unsigned int>
    Stitches::sequence_of(const std::string &spec,
                          const std::string &entry) const
    {
      Stitches named = *this;
      if (spec == "bottom_up")
        named.order = InsertionOrder::bottom_up;
      else if (spec == "top_down")
        named.order = InsertionOrder::top_down;
      else if (spec == "centre_out")
        named.order = InsertionOrder::centre_out;
      else
        {
          named.order = InsertionOrder::custom;
          named.custom_order.clear();
          for (const auto &item : Utilities::split_string_list(spec, ','))
            {
              const bool digits =
                !item.empty() &&
                item.find_first_not_of("0123456789") == std::string::npos;
              const int k = digits ? Utilities::string_to_int(item) : 0;
              if (!digits || k < 1 || k > int(n_sites))
                throw InputError("parameter '" + entry + "' has the order '" +
                                 spec +
                                 "': use bottom_up, top_down, centre_out or a "
                                 "comma-separated list of sites in 1.." +
                                 std::to_string(n_sites));
              named.custom_order.push_back(k);
            }
        }
      return named.sequence();
    }

    void
    Stitches::declare_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Stitches");
      {
        prm.declare_entry("Number of sites",
                          "10",
                          Patterns::Integer(1, 100),
                          "n: stitch sites per flank, at reference heights "
                          "y_k = (H - d) + k d / n, k = 1..n (k = n is the "
                          "top corner of the flank).");
        prm.declare_entry("Stitches inserted",
                          "7",
                          Patterns::Integer(0, 100),
                          "How many stitches are tied: the m lowest sites "
                          "1..m, in the insertion order. Ignored for a custom "
                          "order.");
        prm.declare_entry("Insertion order",
                          "bottom_up",
                          Patterns::Selection(
                            "bottom_up|top_down|centre_out|custom"),
                          "Order in which the stitches are tied: of the "
                          "'Stitches inserted' lowest sites 1..m bottom up, "
                          "top down, or centre out (the middle one first, "
                          "then alternately above and below), or the "
                          "'Custom order'.");
        prm.declare_entry("Custom order",
                          "",
                          Patterns::List(Patterns::Integer(1, 100), 0),
                          "Comma-separated site indices, tied in this order "
                          "(Insertion order = custom), e.g. 4, 1, 7.");
        prm.declare_entry("Insertion mode",
                          "sequential",
                          Patterns::Selection("sequential|simultaneous"),
                          "'sequential': the stitches are pulled closed one "
                          "after the other in the insertion order, each over "
                          "'Increments per stitch' increments, and stay tied. "
                          "'simultaneous': all of them together over "
                          "'Increments per stitch' increments.");
        prm.declare_entry("Increments per stitch",
                          "4",
                          Patterns::Integer(1, 10000),
                          "Load increments over which each stitch is pulled "
                          "closed.");
        prm.declare_entry("Closure fraction",
                          "1",
                          Patterns::Double(0.0, 1.0),
                          "Share of its gap a stitch closes: 1 brings the two "
                          "sites together, 0.2 shortens the gap it finds "
                          "when it is inserted by 20% (a partly tightened "
                          "suture). Must be > 0.");
        prm.declare_entry("Bite width",
                          "0",
                          Patterns::Double(0.0, 10.0),
                          "Length of flank each stitch grips, centred at its "
                          "site and measured along the flank: every flank "
                          "node within half of it is tied to the point at "
                          "the same reference height on the other flank. 0 "
                          "ties single node pairs (the seed paper; "
                          "mesh-dependent in 2D). Units: m.");
        prm.declare_entry("Site fractions",
                          "",
                          Patterns::List(Patterns::Double(0.0, 1.0), 0),
                          "Where the sites lie along the wound faces, as "
                          "fractions of each face's arc length from the end "
                          "where the two faces meet (the apex of a V), "
                          "increasing, one per site (their count is then "
                          "'Number of sites'); a left-face point is tied to "
                          "the point at the same fraction of the right face. "
                          "Empty: k / n, k = 1..n (for the V: the heights "
                          "y_k above). Generator = file only; the V's sites "
                          "are fixed by the Geometry section.");
        prm.declare_entry("Suture spacing along z",
                          "0",
                          Patterns::Double(0.0, 10.0),
                          "3D only: distance between interrupted sutures "
                          "along the wound (z). Each stitch row is then "
                          "n = floor(W / spacing) separate sutures at "
                          "z = W/2 + (j - (n - 1)/2) spacing, each gripping "
                          "the flank over 'Bite width' along z as well (0: "
                          "the node layer at its z, which the mesh must "
                          "have). 0: every stitch ties its whole line along "
                          "z (a continuous suture). Units: m.");
      }
      prm.leave_subsection();
    }

    void
    Stitches::parse_parameters(ParameterHandler &prm)
    {
      prm.enter_subsection("Stitches");
      {
        n_sites             = prm.get_integer("Number of sites");
        n_inserted          = prm.get_integer("Stitches inserted");
        const std::string o = prm.get("Insertion order");
        order               = o == "bottom_up"  ? InsertionOrder::bottom_up :
                              o == "top_down"   ? InsertionOrder::top_down :
                              o == "centre_out" ? InsertionOrder::centre_out :
                                                  InsertionOrder::custom;
        custom_order.clear();
        for (const auto &item :
             Utilities::split_string_list(prm.get("Custom order")))
          custom_order.push_back(Utilities::string_to_int(item));
        mode                  = prm.get("Insertion mode") == "sequential" ?
                                  InsertionMode::sequential :
                                  InsertionMode::simultaneous;
        increments_per_stitch = prm.get_integer("Increments per stitch");
        closure_fraction      = prm.get_double("Closure fraction");
        bite_width            = prm.get_double("Bite width");
        suture_spacing        = prm.get_double("Suture spacing along z");
        site_fractions.clear();
        for (const auto &item :
             Utilities::split_string_list(prm.get("Site fractions")))
          site_fractions.push_back(Utilities::string_to_double(item));
      }
      prm.leave_subsection();
    }

    void
    Stitches::validate(const Geometry    &geometry,
                       const bool         file_scene,
                       const unsigned int elements_along_wound_length) const
    {
      const Stitches &s  = *this;
      const Geometry &g  = geometry;
      const double    wl = g.left_half_width(), wr = g.right_half_width();
      if (s.suture_spacing > 0)
        {
          const auto bad = [&](const std::string &allowed) {
            reject("Stitches",
                   "Suture spacing along z",
                   to_string(s.suture_spacing),
                   allowed);
          };
          if (g.dimension != 3)
            bad("needs 'Geometry/Dimension = 3' (0 in 2D)");
          if (file_scene)
            bad("applies to the extruded V only; a 3D scene from a file "
                "places its sutures by 'Site fractions' or 'Scene/Stitch "
                "points' (0)");
          if (s.suture_spacing > g.wound_length)
            bad("must be <= 'Geometry/Wound length' = " +
                to_string(g.wound_length));
          const double layer = g.wound_length / elements_along_wound_length;
          for (const double z : s.suture_positions(g.wound_length))
            if (std::abs(z / layer - std::round(z / layer)) > 1e-6)
              bad("puts a suture at z = " + to_string(z) +
                  ", between the element layers (every " + to_string(layer) +
                  " m, 'Mesh/Elements along wound length'); choose a "
                  "spacing that lands on them");
        }
      if (s.order != InsertionOrder::custom && s.n_inserted > s.n_sites)
        reject("Stitches",
               "Stitches inserted",
               to_string(s.n_inserted),
               "must be <= 'Number of sites' = " + to_string(s.n_sites));
      if (s.order == InsertionOrder::custom)
        {
          std::vector<bool> seen(s.n_sites + 1, false);
          for (const unsigned int k : s.custom_order)
            {
              if (k > s.n_sites)
                reject("Stitches",
                       "Custom order",
                       to_string(k),
                       "site indices must lie in 1.." + to_string(s.n_sites));
              if (seen[k])
                reject("Stitches",
                       "Custom order",
                       to_string(k),
                       "each site may be tied once only");
              seen[k] = true;
            }
        }
      if (!s.site_fractions.empty())
        {
          std::ostringstream given;
          for (const double f : s.site_fractions)
            given << (given.str().empty() ? "" : ", ") << f;
          if (!file_scene)
            reject("Stitches",
                   "Site fractions",
                   given.str(),
                   "applies to a scene read from a file ('Mesh/Generator = "
                   "file'); the V's sites are fixed by its geometry (leave "
                   "it empty)");
          if (s.site_fractions.size() != s.n_sites)
            reject("Stitches",
                   "Site fractions",
                   given.str(),
                   "must give one fraction per site: 'Number of sites' = " +
                     to_string(s.n_sites));
          for (std::size_t k = 0; k < s.site_fractions.size(); ++k)
            if (!(s.site_fractions[k] > 0) ||
                (k > 0 && !(s.site_fractions[k] > s.site_fractions[k - 1])))
              reject("Stitches",
                     "Site fractions",
                     given.str(),
                     "must increase strictly within (0, 1]");
        }
      if (!file_scene)
        {
          // the shorter flank's site spacing, measured along the flank
          const double w       = std::min(wl, wr);
          const double spacing = std::hypot(g.notch_depth, w) / s.n_sites;
          if (!(s.bite_width >= 0 && s.bite_width < spacing))
            reject("Stitches",
                   "Bite width",
                   to_string(s.bite_width),
                   "must lie in [0, flank length / Number of sites = " +
                     to_string(spacing) +
                     " m) so that neighbouring bites do not overlap");
          const double flank = std::hypot(g.notch_depth, w);
          if (s.bite_width > 0 && s.bite_width < 1e-6 * flank)
            reject("Stitches",
                   "Bite width",
                   to_string(s.bite_width),
                   "must be 0 (single node pairs) or at least 1e-6 x the "
                   "flank length = " +
                     to_string(1e-6 * flank) +
                     " m: no mesh face is that narrow, and Newton cannot "
                     "converge on a bite it cannot resolve");
        }
      if (!(s.closure_fraction > 0))
        reject("Stitches",
               "Closure fraction",
               to_string(s.closure_fraction),
               "must lie in (0, 1]");
    }

    std::vector<double>
    Stitches::fractions() const
    {
      if (!site_fractions.empty())
        return site_fractions;
      std::vector<double> f;
      for (unsigned int k = 1; k <= n_sites; ++k)
        f.push_back(double(k) / n_sites);
      return f;
    }

    std::vector<double>
    Stitches::suture_positions(const double wound_length) const
    {
      std::vector<double> z;
      if (!(suture_spacing > 0))
        return z;
      const unsigned int n = static_cast<unsigned int>(
        std::floor(wound_length / suture_spacing + 1e-9));
      for (unsigned int j = 0; j < n; ++j)
        z.push_back(0.5 * wound_length +
                    (j - 0.5 * (n - 1.0)) * suture_spacing);
      return z;
    }
  } // namespace Parameters
} // namespace Suture
