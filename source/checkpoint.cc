// Checkpoint and restart of a run (Solid::write_checkpoint and
// Solid::read_checkpoint): the converged state after an increment, with
// everything the rest of the run and its table and VTU series depend on,
// in one boost binary archive written through a temporary file and a
// rename, so that a run killed at any moment leaves a complete checkpoint.

#include <suture/solid.h>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace Suture
{
  using namespace dealii;

  namespace
  {
    const std::string magic = "suture checkpoint 2";

    /**
     * The first entry where two parameter listings (ParameterHandler::Text)
     * differ, with its section, or empty when they agree.
     */
    std::string
    first_difference(const std::string &a, const std::string &b)
    {
      // the entry without indentation, padding and "# default:" comment
      const auto trim = [](const std::string &line) {
        std::istringstream words(line.substr(0, line.find('#')));
        std::string        word, result;
        while (words >> word)
          result += (result.empty() ? "" : " ") + word;
        return result;
      };
      std::istringstream       sa(a), sb(b);
      std::string              la, lb;
      std::vector<std::string> sections;
      while (true)
        {
          const bool ga = static_cast<bool>(std::getline(sa, la));
          const bool gb = static_cast<bool>(std::getline(sb, lb));
          if (!ga && !gb)
            return "";
          const std::string ta = trim(la), tb = trim(lb);
          if (!ga || !gb || ta != tb)
            {
              std::string where;
              for (const std::string &name : sections)
                where += (where.empty() ? "" : "/") + name;
              return "in section '" + where + "' the checkpoint has '" +
                     (ga ? ta : "") + "', this file '" + (gb ? tb : "") + "'";
            }
          if (tb.rfind("subsection ", 0) == 0)
            sections.push_back(tb.substr(11));
          else if (tb == "end" && !sections.empty())
            sections.pop_back();
        }
    }

    /** Archive a StepReport's accepted-state fields. */
    template <class Archive>
    void
    serialize_step(Archive &ar, StepReport &r)
    {
      ar &r.iterations &r.residuals &r.updates &r.rate &r.reaction_norm;
      ar &r.state.energy &r.state.min_det_F &r.state.min_stretch;
      ar &r.state.max_stretch &r.state.max_strain;
    }

    template <class Archive>
    void
    serialize_history(Archive &ar, RunHistory &h)
    {
      ar &h.sites &h.load &h.tension &h.inserted &h.gap;
    }
  } // namespace

  template <int dim>
  std::string
  Solid<dim>::checkpoint_file() const
  {
    return (std::filesystem::path(run_directory) / "checkpoint").string();
  }

  template <int dim>
  std::string
  Solid<dim>::resolved_parameters() const
  {
    std::ostringstream listing;
    prm.print_parameters(listing, ParameterHandler::Text);
    return listing.str();
  }

  template <int dim>
  void
  Solid<dim>::write_checkpoint(const unsigned int increment)
  {
    TimerOutput::Scope t(timer, "checkpoint");
    const std::string  file = checkpoint_file();
    const std::string  tmp  = file + ".tmp";
    {
      std::ofstream                   out(tmp, std::ios::binary);
      boost::archive::binary_oarchive ar(out);
      const std::string  m = magic, listing = resolved_parameters();
      const unsigned int d = dim, i = increment, n = dof_handler.n_dofs();
      ar << m << listing << d << i << n << solution;
      std::vector<double> offsets;
      for (const TieLine &line : ties)
        offsets.push_back(line.insertion_offset);
      ar << offsets;
      serialize_history(ar, run_history);
      serialize_step(ar, last_step);
      ar << total_iterations << max_overlap << assembly_time << solve_time
         << contact_active << *table << series->records();
      AssertThrow(out, ExcIO());
    }
    std::filesystem::rename(tmp, file);
  }

  template <int dim>
  unsigned int
  Solid<dim>::read_checkpoint(
    std::vector<std::pair<double, std::string>> &records)
  {
    const std::string file = checkpoint_file();
    std::ifstream     in(file, std::ios::binary);
    if (!in)
      throw InputError("--restart: there is no checkpoint '" + file +
                       "' of this run ('Output/Checkpoint every' = 0 when it "
                       "ran, or it stopped before its first checkpoint); run "
                       "it without --restart");
    unsigned int increment = 0;
    try
      {
        boost::archive::binary_iarchive ar(in);
        std::string                     m, listing;
        unsigned int                    d = 0, n = 0;
        ar >> m;
        if (m != magic)
          throw InputError("--restart: '" + file + "' is not a checkpoint");
        ar >> listing >> d >> increment >> n;
        if (const std::string diff =
              first_difference(listing, resolved_parameters());
            !diff.empty())
          throw InputError("--restart: the parameter file differs from the "
                           "checkpointed run's (" +
                           diff +
                           "); restart with the same parameters, or run it "
                           "anew without --restart");
        AssertThrow(d == dim && n == dof_handler.n_dofs() &&
                      increment <= load.n_increments(),
                    ExcMessage("checkpoint '" + file +
                               "' does not fit this run's mesh"));
        std::vector<double> offsets;
        ar >> solution >> offsets;
        AssertThrow(offsets.size() == ties.size(), ExcInternalError());
        for (unsigned int j = 0; j < ties.size(); ++j)
          ties[j].insertion_offset = offsets[j];
        serialize_history(ar, run_history);
        serialize_step(ar, last_step);
        ar >> total_iterations >> max_overlap >> assembly_time >> solve_time >>
          contact_active >> *table >> records;
        if (contact != nullptr)
          system->enable_contact(contact_active);
      }
    catch (const boost::archive::archive_exception &e)
      {
        throw InputError("--restart: the checkpoint '" + file +
                         "' cannot be read (" + e.what() + ")");
      }
    // the internal force of the state, for the reactions of the next output
    AffineConstraints<double> unused, correction;
    make_step_constraints(load.time(increment),
                          load.time(increment),
                          unused,
                          correction);
    system->assemble(solution, correction, false, true);
    return increment;
  }

  template void
  Solid<2>::write_checkpoint(const unsigned int);
  template void
  Solid<3>::write_checkpoint(const unsigned int);
  template unsigned int
  Solid<2>::read_checkpoint(std::vector<std::pair<double, std::string>> &);
  template unsigned int
  Solid<3>::read_checkpoint(std::vector<std::pair<double, std::string>> &);
} // namespace Suture
