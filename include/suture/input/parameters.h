#ifndef suture_input_parameters_h
#define suture_input_parameters_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

/**
 * Run-time parameters of a suture simulation.  Every subsection of a `.prm`
 * file is one struct with `declare_parameters()` / `parse_parameters()`;
 * SI units throughout (m, Pa, N), stated in each entry's documentation.
 */
namespace Suture
{
  /**
   * A user error in the input (parameter file, command line, output folder).
   * The message names the entry, the value and what is allowed; the program
   * prints it to stderr and exits non-zero without writing results.
   */
  class InputError : public std::runtime_error
  {
  public:
    explicit InputError(const std::string &message);
  };

  namespace Parameters
  {
    struct AllParameters;

    /** How the two flanks of the V are given. */
    enum class FlankDefinition
    {
      /** opening width w at the top surface and the left share of it */
      width,
      /** flank angles from the vertical, left and right */
      angles
    };

    /** What part of the section is modelled. */
    enum class Domain
    {
      /** the whole section */
      full,
      /** x <= x_c of a mirror-symmetric scene, mirrored across x = x_c */
      left_half
    };

    /**
     * Reference geometry of the tissue section: [0, L] x [0, H] minus a
     * V-shaped notch cut from the top surface, apex at (x_c, H - d).
     * In 3D the section is extruded along z by the wound length.
     */
    struct Geometry
    {
      unsigned int    dimension;
      double          length;
      double          height;
      double          notch_depth;
      double          wound_centre;
      FlankDefinition flank_definition;
      double          opening_width;
      double          left_share;
      double          left_flank_angle;
      double          right_flank_angle;
      double          wound_length;
      Domain          domain;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Extent of the opening left / right of the wound centre at the top
       * surface [m]: the one place the flank definition is turned into
       * sizes (the mesher, the stitch sites and the checks use it). */
      double
      left_half_width() const;
      double
      right_half_width() const;
      /** Check this section's entries, and those of other sections they
       * depend on; throws InputError naming the entry, the value and what
       * is allowed. */
      void
      validate(const AllParameters &all) const;
    };

    /** Which mesher builds the coarse quadrilateral mesh. */
    enum class MeshGenerator
    {
      builtin,
      graded,
      gmsh,
      /** a mesh of one's own scene: a gmsh .msh or .geo with named groups */
      file
    };

    /** Mesh of the V-wound: structured mapped blocks, a graded unstructured
     * mesh, or a gmsh .geo file. */
    struct Mesh
    {
      MeshGenerator generator;
      unsigned int  elements_along_flank;
      unsigned int  elements_below_apex;
      unsigned int  elements_along_half_length;
      double        grading;
      std::string   gmsh_file;
      /** Generator = file: the .msh or .geo */
      std::string mesh_file;
      double      gmsh_size_at_wound;
      double      gmsh_size_far;
      /** graded: edge lengths [m] and their growth with distance */
      double       graded_size_at_flank;
      double       graded_size_at_bite_ends;
      double       graded_size_at_apex;
      double       graded_size_far;
      double       graded_growth;
      unsigned int elements_along_wound_length;
      unsigned int global_refinements;
      /** the largest problem a run may set up (its DoFs) */
      double max_dofs;

      /** What the parameters will build, estimated before anything is. */
      struct SizeEstimate
      {
        double cells, dofs;
        /** bytes: a rough per-DoF figure for the direct solvers */
        double bytes;
        /** MemAvailable of this machine [bytes], 0 if unknown */
        double available;
        /** "N cells, M DoFs, about X GB (... available)" */
        std::string
        describe() const;
      };
      /** @p coarse_cells: the cells of a mesh file (Generator = file), 0
       * before it is read. */
      SizeEstimate
      estimate_size(const AllParameters &all,
                    const double         coarse_cells = 0) const;
      /** Throws InputError when the mesh would exceed 'Max DoFs' or the
       * memory available (for Generator = file once its @p coarse_cells
       * are known, or @p estimated from a script before gmsh meshes it). */
      void
      check_size(const AllParameters &all,
                 const double         coarse_cells,
                 const bool           estimated = false) const;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, and those of other sections they
       * depend on; throws InputError naming the entry, the value and what
       * is allowed. */
      void
      validate(const AllParameters &all) const;
    };

    /** Finite element space: continuous Lagrange elements of a degree. */
    struct FiniteElement
    {
      unsigned int polynomial_degree;
      unsigned int quadrature_order;

      /** Gauss points per direction: the given order or degree + 1. */
      unsigned int
      n_quadrature_points_1d() const;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /** Constitutive laws available. */
    enum class ConstitutiveLaw
    {
      /** S = D E: the seed paper's incremental Hooke law (eq. 8) */
      st_venant_kirchhoff,
      /** exponential stiffening (Demiray-type), neo-Hookean as b -> 0 */
      demiray,
      /** compressible neo-Hookean */
      neo_hookean,
      /** Simo-Miehe decoupled neo-Hookean, one field */
      neo_hookean_decoupled,
      /** fibre-reinforced: neo-Hookean ground matrix and dispersed
       * collagen fibres (goh_material.h) */
      gasser_ogden_holzapfel
    };

    /** 2D kinematic assumption. */
    /** How the volumetric response is discretised. */
    enum class Formulation
    {
      /** the displacement alone (locks as nu -> 0.5) */
      displacement,
      /** Q_k displacement with a discontinuous P_(k-1) pressure condensed on
       * each cell (Q1-P0, Q2-P1): does not lock */
      mixed
    };

    enum class PlaneModel
    {
      plane_strain,
      plane_stress
    };

    /** Isotropic hyperelastic tissue. */
    struct Material
    {
      ConstitutiveLaw law;
      double          youngs_modulus;
      double          poissons_ratio;
      PlaneModel      plane_model;
      Formulation     formulation = Formulation::displacement;
      /** b of the Demiray law (dimensionless) */
      double stiffening_exponent = 0;
      /** the Gasser-Ogden-Holzapfel fibres: k1 [Pa], k2 [-], the
       * dispersion kappa_f in [0, 1/3], the families' angles [degrees] in
       * the plane normal to fibre_plane_normal (the defaults: Ni Annaidh et
       * al. 2012's fit and the calibrated angle, doc/skin_law.md) */
      double fibre_k1 = 243.6e6, fibre_k2 = 0.1327, fibre_dispersion = 0.1404;
      std::vector<double>  fibre_angles       = {31, -31};
      dealii::Tensor<1, 3> fibre_plane_normal = dealii::Tensor<1, 3>({0, 0, 1});
      /** small-strain linear elasticity instead of the geometrically
       * non-linear model (a model reduction) */
      bool small_strain;

      /** First Lame constant lambda = E nu / ((1 + nu)(1 - 2 nu)) [Pa]. */
      double
      lambda() const;
      /** Shear modulus mu = E / (2 (1 + nu)) [Pa]. */
      double
      mu() const;
      /** Bulk modulus kappa = E / (3 (1 - 2 nu)) [Pa]. */
      double
      kappa() const;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, and those of other sections they
       * depend on; throws InputError naming the entry, the value and what
       * is allowed. */
      void
      validate(const AllParameters &all) const;
    };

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
      /** Check this section's entries, and those of other sections they
       * depend on; throws InputError naming the entry, the value and what
       * is allowed. */
      void
      validate(const AllParameters &all) const;
    };

    /**
     * A suture-sequence study: the same scene run once per insertion order,
     * with a report of the stitch forces per order.
     */
    struct SequenceStudy
    {
      /** order specifications as given (empty: no study) */
      std::vector<std::string> orders;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, and those of other sections they
       * depend on; throws InputError naming the entry, the value and what
       * is allowed. */
      void
      validate(const AllParameters &all) const;
    };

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
      /** Check this section's entries, and those of other sections they
       * depend on; throws InputError naming the entry, the value and what
       * is allowed. */
      void
      validate(const AllParameters &all) const;
    };

    /** Which manufactured-solution study to run instead of the scene. */
    enum class ManufacturedDomain
    {
      none,
      /** the square [0, H] x [0, H] */
      square,
      /** the V-wound section of the Geometry and Mesh sections */
      v_wound
    };

    /**
     * Verification by a manufactured solution: a convergence study of the
     * solver under uniform refinement against a known large deformation.
     */
    struct Verification
    {
      ManufacturedDomain domain;
      unsigned int       levels;
      unsigned int       load_steps;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, and those of other sections they
       * depend on; throws InputError naming the entry, the value and what
       * is allowed. */
      void
      validate(const AllParameters &all) const;
    };

    /** What the outer boundaries are held by. */
    enum class SideSupport
    {
      /** u_x = 0, u_y free (the seed paper) */
      roller,
      /** u = 0 */
      clamped,
      /** traction free */
      free
    };

    /** Dirichlet data on the outer boundaries. */
    struct BoundaryConditions
    {
      SideSupport bottom;
      SideSupport sides;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /**
     * A scene read from a mesh file ('Mesh/Generator = file'): which of its
     * named groups (gmsh physical groups) are the wound's faces, which are
     * held and how, and where the stitches enter.
     */
    struct Scene
    {
      /** the physical curves (3D: surfaces) of the wounds' two faces,
       * wound by wound (one entry each for one wound) */
      std::vector<std::string> left_faces, right_faces;

      /** The number of wounds (0: a scene of loads alone). */
      unsigned int
      n_wounds() const
      {
        return left_faces.size();
      }

      /** Whether @p group is one of the wounds' faces. */
      bool
      is_wound_face(const std::string &group) const
      {
        for (unsigned int w = 0; w < n_wounds(); ++w)
          if (group == left_faces[w] || group == right_faces[w])
            return true;
        return false;
      }
      /** a support: the named boundary and the components held at 0 */
      struct Support
      {
        std::string group;
        bool        component[3] = {false, false, false};
        /** 'fixed': every component of the dimension */
        bool fixed = false;
      };
      std::vector<Support> supports;
      /** the stitches' entry points on the left face (x, y) [m]; empty:
       * at 'Stitches/Site fractions' */
      std::vector<std::pair<double, double>> stitch_points;
      /** each stitch's point on the right face (x, y) [m], site by site;
       * empty: at the left point's arc-length fraction */
      std::vector<std::pair<double, double>> partner_points;
      /** a prescribed displacement: a component of a named boundary's
       * DoFs follows an expression of x, y (z) and the load factor
       * 'lambda' [m] */
      struct Prescribed
      {
        std::string  group;
        unsigned int component;
        std::string  expression;
      };
      std::vector<Prescribed> prescribed;
      /** a dead traction on a named boundary per reference area [Pa]: one
       * expression of x, y (z) and lambda per component */
      struct Traction
      {
        std::string              group;
        std::vector<std::string> expressions;
      };
      std::vector<Traction> tractions;
      /** a follower pressure on a named boundary [Pa], pushing against the
       * deformed outward normal: an expression of x, y (z) and lambda */
      struct Pressure
      {
        std::string group;
        std::string expression;
      };
      std::vector<Pressure> pressures;
      /** a body force per reference volume [N/m^3], one expression per
       * component (empty: none) */
      std::vector<std::string> body_force;
      /** the load factor lambda over the run's load parameter: (load,
       * factor) points, piecewise linear, held beyond the last */
      std::vector<std::pair<double, double>> load_curve;
      /** increments of a loading phase before the stitches (0: none) */
      unsigned int load_increments;
      /** a tissue region with its own law: a physical surface of the mesh
       * file and the law, E, nu (and the Demiray exponent) that replace
       * the Material section's there */
      struct Region
      {
        std::string     group;
        ConstitutiveLaw law;
        double          youngs_modulus;
        double          poissons_ratio;
        double          stiffening_exponent = 0;
        /** a Gasser-Ogden-Holzapfel region's fibre angles [degrees]
         * (empty: the Material section's) */
        std::vector<double> fibre_angles;

        /** @p base (the Material section) with this region's law and
         * constants. */
        Material
        applied_to(const Material &base) const;
      };
      std::vector<Region> regions;

      /** No wound: both face names empty (a scene of loads alone). */
      bool
      no_wound() const
      {
        return left_faces.empty() && right_faces.empty();
      }
      /** Prescribed displacements, tractions or a body force are given. */
      bool
      has_loads() const
      {
        return !prescribed.empty() || !tractions.empty() ||
               !pressures.empty() || !body_force.empty();
      }

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, and those of other sections they
       * depend on; throws InputError naming the entry, the value and what
       * is allowed. */
      void
      validate(const AllParameters &all) const;
      /** The loads' part of validate(). */
      void
      validate_loads(const AllParameters &all) const;
    };

    /** Equilibrium iterations per increment. */
    enum class SolutionMode
    {
      /** one linear solve per increment, no equilibrium correction */
      incremental,
      /** incremental-iterative Newton-Raphson */
      newton
    };

    /** Non-linear and linear solver controls. */
    struct Solver
    {
      SolutionMode mode;
      double       residual_tolerance_relative;
      double       residual_tolerance_absolute;
      double       update_tolerance;
      unsigned int max_newton_iterations;
      unsigned int max_increment_cuts;
      /** a sub-step this easy (linear solves) doubles the next; 0: never */
      unsigned int easy_step_iterations = 5;
      /** converged states below this principal stretch are rejected */
      double min_admissible_stretch = 0;
      /** energy line search on Newton corrections, and its halvings */
      bool         line_search       = false;
      unsigned int line_search_steps = 6;
      /**
       * Newton corrections on a tangent that is not positive definite
       * are solved on a shifted one (a descent direction); resolved from
       * 'Indefinite tangent' (auto: not for St. Venant-Kirchhoff, whose
       * energy falls toward collapse)
       */
      bool shift_indefinite = true;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /** Which linear solver a Newton iteration uses. */
    enum class LinearSolverType
    {
      /** direct below 'Direct solver limit' DoFs, AMG-CG above */
      automatic,
      /** sparse direct (UMFPACK) */
      direct,
      /** conjugate gradients with Trilinos ML algebraic multigrid */
      amg_cg
    };

    /** Which sparse direct solver factorises a deal.II matrix. */
    enum class DirectSolver
    {
      /** CHOLMOD's supernodal Cholesky, symbolic analysis reused; LU where
       * the tangent is not positive definite */
      cholmod,
      /** UMFPACK's LU */
      umfpack
    };

    /** Whose vectors and matrices the linear algebra uses. */
    enum class BackEnd
    {
      /** deal.II's on one MPI rank, Trilinos' on more */
      automatic,
      /** deal.II's sparse matrices (UMFPACK direct solves): one rank */
      dealii,
      /** Trilinos' distributed ones (Amesos KLU direct solves) */
      trilinos
    };

    struct LinearSolver
    {
      BackEnd          back_end = BackEnd::automatic;
      LinearSolverType type     = LinearSolverType::automatic;
      /** 'Direct solver limit', 0 for 'auto' (see direct_limit_in()) */
      unsigned int direct_limit = 0;
      /** the DoFs up to which 'Type = auto' solves directly in @p dim
       * dimensions: the given limit, or by measurement 1000000 in 2D and
       * 150000 in 3D */
      unsigned int
      direct_limit_in(const unsigned int dim) const
      {
        return direct_limit > 0 ? direct_limit : dim == 2 ? 1000000 : 150000;
      }
      DirectSolver direct = DirectSolver::cholmod;
      /** nested dissection (METIS) for CHOLMOD, else minimum degree */
      bool nested_dissection = true;
      /** hand ML the rotations too, not only the translations */
      bool   rigid_body_modes = true;
      double krylov_tolerance = 1e-8;
      /** Eisenstat-Walker forcing terms instead of a fixed tolerance */
      bool         eisenstat_walker      = false;
      unsigned int max_krylov_iterations = 1000;
      /** rebuild the AMG hierarchy when iterations grow by this factor */
      double rebuild_growth = 1.5;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    /** How much the program prints. */
    enum class Verbosity
    {
      quiet,
      normal,
      verbose
    };

    /** When the mesh is refined adaptively. */
    enum class AdaptiveRefinement
    {
      none,
      /** after every converged increment, then re-equilibrated */
      between_increments,
      /** after the last increment, a number of cycles */
      final_state
    };

    /** Refinement indicator. */
    enum class RefinementIndicator
    {
      /** Kelly's jump of the displacement gradient across faces */
      kelly,
      /** Kelly weighted toward the tied stitch sites */
      stitch_weighted,
      /** the dual-weighted residual of the stitch-force sum (error_estimate.h)
       */
      goal_oriented
    };

    /** Adaptive mesh refinement. */
    struct Adaptivity
    {
      AdaptiveRefinement  mode;
      RefinementIndicator indicator;
      double              refine_fraction;
      double              coarsen_fraction;
      unsigned int        max_level;
      unsigned int        max_cells;
      unsigned int        cycles;
      /** after the run, solve the whole sequence again from u = 0 on the
       * final mesh and compare (a check of the transfer) */
      bool compare_fresh_solve;
      /** 'Goal' of goal_oriented: 0 the stitch-force sum, k the tension of
       * stitch k */
      unsigned int goal_stitch = 0;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, and those of other sections they
       * depend on; throws InputError naming the entry, the value and what
       * is allowed. */
      void
      validate(const AllParameters &all) const;
    };

    /** Whether the wound faces touch (issue #5). */
    enum class ContactMode
    {
      /** the seed paper's model: tissue may pass through tissue */
      off,
      /** penalty contact from the first increment */
      on,
      /** off until the flanks cross, then on (the increment re-solved) */
      automatic
    };

    /** Frictionless penalty contact between two boundary surfaces. */
    struct Contact
    {
      ContactMode mode = ContactMode::off;
      /** boundary ids: the slave's quadrature points meet the master */
      dealii::types::boundary_id slave = 6, master = 7;
      /** eps = factor E' / h */
      double penalty_factor = 100;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, and those of other sections they
       * depend on; throws InputError naming the entry, the value and what
       * is allowed. */
      void
      validate(const AllParameters &all) const;
    };

    /** How a refinement study refines one discretisation. */
    enum class StudyRefinement
    {
      /** 'Mesh/Global refinements' set to each level of a range */
      uniform,
      /** a start level, then cycles of adaptive refinement of the final
       * state (the Adaptivity section's indicator, fractions and limits) */
      adaptive
    };

    /**
     * One discretisation of a refinement study, written as
     * `Q<k> uniform <a>..<b>` or `Q<k> adaptive <a> cycles <c>`.
     */
    struct Discretisation
    {
      unsigned int    degree;
      StudyRefinement refinement;
      unsigned int    first_level;
      /** uniform: the finest level; adaptive: first_level */
      unsigned int last_level;
      /** adaptive: cycles after the first solve; uniform: 0 */
      unsigned int cycles;

      /** e.g. q2_uniform, q1_adaptive: folder and curve names */
      std::string
      label() const;

      /** Parses @p spec; throws InputError naming @p entry otherwise. */
      static Discretisation
      parse(const std::string &spec, const std::string &entry);
    };

    /**
     * A refinement study: the scene run with several discretisations,
     * each at several resolutions, with the cost and the quantities of
     * interest of every run, their errors against a Richardson
     * extrapolation and a speed-versus-error report.
     */
    struct RefinementStudy
    {
      /** empty: no study */
      std::vector<Discretisation> discretisations;
      /** degree of the uniform discretisation the reference is
       * extrapolated from (0: the highest degree among the uniform ones) */
      unsigned int reference_degree;
      /** how many of its finest levels enter the extrapolation (>= 3) */
      unsigned int richardson_levels;
      /** x of the top-surface points whose displacement is reported [m] */
      std::vector<double> surface_points;
      /** the largest first principal stress is taken this far from the
       * apex and the tied stitch sites [m] */
      double exclusion_radius;
      /** relative errors of the stitch-force sum the report resolves */
      std::vector<double> tolerances;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, and those of other sections they
       * depend on; throws InputError naming the entry, the value and what
       * is allowed. */
      void
      validate(const AllParameters &all) const;
    };

    /**
     * Model reductions compared with the full model on the scene: the
     * error each makes on the quantities of interest and the time it saves.
     */
    struct ModelReductions
    {
      /** small_strain, incremental (empty: none) */
      std::vector<std::string> reductions;
      /** largest relative error on the stitch forces and the energy that
       * makes a reduction adequate */
      double tolerance;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, and those of other sections they
       * depend on; throws InputError naming the entry, the value and what
       * is allowed. */
      void
      validate(const AllParameters &all) const;
    };

    /** Goal-oriented error estimates of the stitch forces (error_estimate.h).
     */
    struct ErrorEstimate
    {
      /** estimate the discretisation error of every stitch tension */
      bool stitch_forces = false;
      /** ... of the potential energy: the strain energy (with contact:
       * and the penalty's) and the dead loads' potential */
      bool energy = false;
      /** ... of every 'Output/Probe points' displacement component */
      bool probe_displacements = false;

      /** whether the run needs the estimator: the estimate asked for, or
       * the goal-oriented refinement indicator */
      bool
      needed(const AllParameters &all) const;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, and those of other sections they
       * depend on; throws InputError naming the entry, the value and what
       * is allowed. */
      void
      validate(const AllParameters &all) const;
    };

    /** Where and what the program writes. */
    struct Output
    {
      std::string directory;
      std::string run_name;
      Verbosity   verbosity;
      bool        test_mode;
      bool        write_vtu;
      /** write a checkpoint after every k-th increment; 0: never */
      unsigned int checkpoint_every = 0;
      /** resume from the run folder's checkpoint (command line --restart) */
      bool restart = false;
      /** reference points whose displacement every increment reports
       * (x, y, z; z = 0 in 2D) [m] */
      std::vector<std::array<double, 3>> probe_points;

      /** `directory/run_name` */
      std::string
      run_directory() const;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
      /** Check this section's entries, and those of other sections they
       * depend on; throws InputError naming the entry, the value and what
       * is allowed. */
      void
      validate(const AllParameters &all) const;
    };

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
