// The run folder: its lock, its manifest of the files runs wrote there,
// the removal of exactly those before a fresh run, every file written
// through a temporary name, and the run log (see run_folder.h).

#include <deal.II/base/mpi.h>

#include <suture/io/output.h>
#include <suture/io/output_parameters.h>
#include <suture/io/run_folder.h>

#include <fcntl.h>
#include <linux/fs.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <sys/resource.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <streambuf>
#include <vector>

namespace Suture
{
  using namespace dealii;
  namespace fs = std::filesystem;

  namespace
  {
    const char *const lock_name     = ".suture-lock";
    const char *const manifest_name = ".suture-manifest";
    const char *const manifest_head =
      "# The files that runs of suture wrote into this folder, one relative\n"
      "# path a line (a folder ends in /); a fresh run removes exactly these.\n";

    /**
     * The log: the text held in memory until a run folder exists, then its
     * log.txt, written through at once (the log outlives main: a run that
     * ends in an exception or MPI_Abort keeps every line).
     */
    struct LogSink
    {
      std::string   held;
      std::ofstream file;

      void
      write(const char *s, const std::streamsize n)
      {
        if (file.is_open())
          file.write(s, n).flush();
        else
          held.append(s, n);
      }
    };

    /** A stream buffer that passes everything to the console's buffer and
     * to the log. */
    class LogTee : public std::streambuf
    {
    public:
      LogTee(std::streambuf *console, LogSink &sink)
        : console(console)
        , sink(sink)
      {}

    protected:
      int
      overflow(int c) override
      {
        if (c == traits_type::eof())
          return traits_type::not_eof(c);
        const char ch = traits_type::to_char_type(c);
        return xsputn(&ch, 1) == 1 ? c : traits_type::eof();
      }

      std::streamsize
      xsputn(const char *s, std::streamsize n) override
      {
        sink.write(s, n);
        return console->sputn(s, n);
      }

      int
      sync() override
      {
        return console->pubsync();
      }

    private:
      std::streambuf *console;
      LogSink        &sink;
    };

    /** The run log of rank 0, or nullptr (other ranks, or not started);
     * never freed: std::cout uses it until the program ends. */
    LogSink *&
    run_log()
    {
      static LogSink *log = nullptr;
      return log;
    }

    /** A run folder this process holds: its lock and manifest (open), and
     * the relative paths the manifest lists. */
    struct HeldFolder
    {
      fs::path              folder;
      int                   lock_fd     = -1;
      int                   manifest_fd = -1;
      std::set<std::string> listed;
    };

    /** The folders this process holds the lock of (rank 0). */
    std::vector<HeldFolder> &
    held_folders()
    {
      static std::vector<HeldFolder> held;
      return held;
    }

    /** @p p relative to @p folder if it lies inside it, empty if not. */
    std::string
    inside(const fs::path &folder, const fs::path &p)
    {
      const auto [f, q] =
        std::mismatch(folder.begin(), folder.end(), p.begin(), p.end());
      if (f != folder.end() || q == p.end())
        return "";
      return p.lexically_relative(folder).generic_string();
    }

    /** The held folder that holds @p p (absolute, normal), and @p p
     * relative to it; nullptr if none does. */
    HeldFolder *
    holder_of(const fs::path &p, std::string &relative)
    {
      for (HeldFolder &h : held_folders())
        if (relative = inside(h.folder, p); !relative.empty())
          return &h;
      return nullptr;
    }

    /** @p file made absolute and normal, its folder's symbolic links
     * resolved (it need not exist). */
    fs::path
    normal(const std::string &file)
    {
      return fs::weakly_canonical(fs::absolute(file)).lexically_normal();
    }

    std::string
    named(const std::string &directory)
    {
      return "output folder '" + directory +
             "' (parameters 'Output/Directory' and 'Output/Run name')";
    }

    /** Why a file cannot be made in the existing folder @p folder (a probe
     * made and removed at once), empty if it can. */
    std::string
    cannot_write_in(const fs::path &folder)
    {
      std::string name = (folder / ".suture-probe-XXXXXX").string();
      const int   fd   = ::mkstemp(name.data());
      if (fd < 0)
        return std::strerror(errno);
      ::close(fd);
      ::unlink(name.c_str());
      return "";
    }

    /**
     * Why @p directory cannot be a run folder's place: it cannot be created
     * or written.  With @p create it is created (if needed); without, the
     * nearest existing folder above it is checked instead and nothing is
     * left.  Empty if it can.
     */
    std::string
    unusable(const std::string &directory, const bool create)
    {
      const auto refuse = [&](const std::string &what) {
        return named(directory) + " " + what + ". Choose a writable folder.";
      };
      std::error_code error;
      if (fs::exists(directory, error) && !fs::is_directory(directory, error))
        return refuse("cannot be created: it is a file, not a folder");
      if (create)
        {
          fs::create_directories(directory, error);
          if (error || !fs::is_directory(directory))
            return refuse("cannot be created: " +
                          (error ? error.message() : "not a directory"));
        }
      fs::path existing = fs::absolute(directory);
      while (!fs::exists(existing, error) && existing.has_relative_path())
        existing = existing.parent_path();
      if (!fs::is_directory(existing, error))
        return refuse("cannot be created: '" + existing.string() +
                      "' is not a folder");
      if (const std::string why = cannot_write_in(existing); !why.empty())
        return existing == fs::absolute(directory) ?
                 refuse("is not writable (" + why + ")") :
                 refuse("cannot be created: '" + existing.string() +
                        "' is not writable (" + why + ")");
      return "";
    }

    /** The entries a manifest lists: relative, normal paths inside the
     * folder (any other line of an untrusted manifest is ignored). */
    std::set<std::string>
    read_manifest(const fs::path &file)
    {
      std::set<std::string> listed;
      std::ifstream         in(file);
      std::string           line;
      while (std::getline(in, line))
        {
          if (line.empty() || line[0] == '#')
            continue;
          const bool     folder = line.back() == '/';
          const fs::path p(folder ? line.substr(0, line.size() - 1) : line);
          if (p.empty() || !p.is_relative() ||
              p.lexically_normal().generic_string() != p.generic_string() ||
              *p.begin() == "..")
            continue;
          listed.insert(line);
        }
      return listed;
    }

    /** Whether a file's attributes forbid removing it (immutable or
     * append-only, which even root cannot remove). */
    bool
    pinned(const fs::path &file)
    {
      const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_NOFOLLOW);
      if (fd < 0)
        return false;
      int        flags = 0;
      const bool got   = ::ioctl(fd, FS_IOC_GETFLAGS, &flags) == 0;
      ::close(fd);
      return got && (flags & (FS_IMMUTABLE_FL | FS_APPEND_FL)) != 0;
    }

    /**
     * What a fresh run does with a folder: the listed files it removes,
     * the listed folders it removes if they end up empty, and the entries
     * it keeps (that no run wrote).
     */
    struct Clearing
    {
      std::vector<fs::path>    files;
      std::vector<fs::path>    folders;
      std::vector<std::string> kept;
    };

    /**
     * Why the existing folder @p folder cannot be this run's (empty if it
     * can), and, when @p fresh, what clearing it means.  @p directory is
     * the name for the messages.
     */
    std::string
    inspect(const fs::path    &folder,
            const std::string &directory,
            const bool         fresh,
            Clearing          &clearing)
    {
      const bool has_lock     = fs::exists(folder / lock_name);
      const bool has_manifest = fs::exists(folder / manifest_name);
      std::vector<std::string> entries;
      for (const auto &entry : fs::directory_iterator(folder))
        {
          const std::string name = entry.path().filename().string();
          // (a writability probe a killed run left behind is its own)
          if (name != lock_name && name != manifest_name &&
              name.rfind(".suture-probe-", 0) != 0)
            entries.push_back(name + (entry.is_directory() ? "/" : ""));
        }
      std::sort(entries.begin(), entries.end());
      if (!has_lock && !entries.empty())
        return named(directory) +
               " holds files that no run of this program wrote (e.g. '" +
               entries.front() +
               "'); a run writes only into a folder of its own: choose "
               "another 'Output/Run name', or move the files away";
      if (has_lock && !has_manifest && !entries.empty())
        return named(directory) +
               " was written by an earlier version of this program, which "
               "kept no list of the files it wrote (e.g. '" +
               entries.front() +
               "'), so no run can tell them from yours: empty the folder, or "
               "choose another 'Output/Run name'";
      if (!fresh)
        return "";

      const std::set<std::string> listed =
        read_manifest(folder / manifest_name);
      for (const std::string &entry : listed)
        {
          const bool      is_folder = entry.back() == '/';
          const fs::path  p         = folder / entry;
          std::error_code error;
          const auto      status = fs::symlink_status(p, error);
          if (error || !fs::exists(status))
            continue;
          if (is_folder)
            {
              if (fs::is_directory(status))
                clearing.folders.push_back(p);
              continue;
            }
          if (fs::is_directory(status))
            continue; // a folder now where a run wrote a file: not its own
          const bool immutable = pinned(p);
          if (immutable || ::access(p.parent_path().c_str(), W_OK | X_OK) != 0)
            return named(directory) + " holds '" + entry +
                   "', which an earlier run wrote and this run cannot "
                   "remove (" +
                   (immutable ? "it is immutable or append-only" :
                                "its folder is not writable") +
                   "); nothing was removed: make it removable, or choose "
                   "another 'Output/Run name'";
          clearing.files.push_back(p);
        }
      // what stays: every entry no run wrote (a listed folder that holds
      // one stays with it)
      const auto listed_file = [&](const fs::path &p) {
        return listed.count(p.lexically_relative(folder).generic_string()) > 0;
      };
      for (const std::string &entry : entries)
        {
          const fs::path p       = folder / fs::path(entry).lexically_normal();
          bool           foreign = false;
          if (fs::is_directory(fs::symlink_status(p)))
            {
              for (auto i = fs::recursive_directory_iterator(p);
                   i != fs::recursive_directory_iterator() && !foreign;
                   ++i)
                foreign = !i->is_directory() && !listed_file(i->path());
              foreign = foreign || listed.count(entry) == 0;
            }
          else
            foreign = !listed_file(p);
          if (foreign)
            clearing.kept.push_back(entry);
        }
      for (const char *own : {"log.txt", "parameters.prm"})
        if (std::find(clearing.kept.begin(), clearing.kept.end(), own) !=
            clearing.kept.end())
          return named(directory) + " holds '" + own +
                 "', which every run writes, but no run wrote this one: "
                 "move it away, or choose another 'Output/Run name'";
      return "";
    }

    /** The entries @p clearing keeps, for the note. */
    std::string
    kept_list(const Clearing &clearing)
    {
      std::string list;
      for (unsigned int k = 0; k < clearing.kept.size() && k < 5; ++k)
        list += (k ? ", " : "") + clearing.kept[k];
      if (clearing.kept.size() > 5)
        list += " and " + std::to_string(clearing.kept.size() - 5) + " more";
      return list;
    }

    /** The refusal of @p directory, whose lock @p lock a live run holds
     * (its pid in the lock file). */
    std::string
    in_use(const std::string &directory, const fs::path &lock)
    {
      std::string   pid;
      std::ifstream in(lock);
      std::getline(in, pid);
      return named(directory) + " is in use by another live run (pid " +
             (pid.empty() ? "unknown" : pid) +
             "); wait for it to end, or choose another 'Output/Run name'";
    }

    /** Append @p line to the manifest @p fd. */
    void
    append(const int fd, const std::string &line)
    {
      const std::string text = line + "\n";
      if (::write(fd, text.data(), text.size()) !=
          static_cast<ssize_t>(text.size()))
        throw WriteFailure("the run folder's manifest (" +
                           std::string(manifest_name) +
                           ") cannot be written (" + std::strerror(errno) +
                           "); nothing more was written");
    }

    /** Record @p p (absolute, normal; @p folder: a folder, listed with a
     * trailing /) in its holder's manifest. */
    void
    record(const fs::path &p, const bool folder)
    {
      std::string relative;
      HeldFolder *h = holder_of(p, relative);
      if (h == nullptr)
        return;
      if (folder)
        relative += "/";
      if (h->listed.count(relative) > 0)
        return;
      std::error_code error;
      if (!folder && fs::exists(fs::symlink_status(p, error)))
        throw InputError(named(h->folder.string()) + " holds '" + relative +
                         "', which this run would write, but no run wrote "
                         "it: a run never overwrites a file of yours. Move it "
                         "away, or choose another 'Output/Run name'");
      append(h->manifest_fd, relative);
      h->listed.insert(relative);
    }

    /**
     * Lock, clear (when @p fresh) and log into @p directory; the reason it
     * cannot be the run's, or empty.  Rank 0.
     */
    std::string
    take(const std::string &directory, const bool fresh)
    {
      if (std::string why = unusable(directory, true); !why.empty())
        return why;
      const fs::path folder = fs::canonical(directory);
      {
        std::string relative;
        if (holder_of(folder, relative) != nullptr)
          {
            // a study's run: its folder, and every folder between
            for (fs::path p = folder; holder_of(p, relative) != nullptr;
                 p          = p.parent_path())
              record(p, true);
            return "";
          }
      }
      Clearing clearing;
      if (std::string why = inspect(folder, directory, fresh, clearing);
          !why.empty())
        return why;

      const fs::path lock = folder / lock_name;
      const int      fd   = ::open(lock.c_str(), O_RDWR | O_CREAT, 0644);
      if (fd < 0)
        return named(directory) + ": its lock file cannot be made (" +
               std::strerror(errno) + ")";
      if (::flock(fd, LOCK_EX | LOCK_NB) != 0)
        {
          ::close(fd);
          return in_use(directory, lock);
        }
      const std::string pid = std::to_string(::getpid()) + "\n";
      if (::ftruncate(fd, 0) != 0 || ::write(fd, pid.data(), pid.size()) !=
                                       static_cast<ssize_t>(pid.size()))
        {
          ::close(fd);
          return named(directory) + ": its lock file cannot be written";
        }

      // an earlier run's files go before this run writes anything; every
      // other entry stays
      for (const fs::path &p : clearing.files)
        {
          std::error_code error;
          fs::remove(p, error);
          if (error)
            {
              ::close(fd);
              return named(directory) + ": '" +
                     p.lexically_relative(folder).string() +
                     "', which an earlier run wrote, cannot be removed (" +
                     error.message() + ")";
            }
        }
      std::sort(clearing.folders.rbegin(), clearing.folders.rend());
      for (const fs::path &p : clearing.folders)
        {
          std::error_code error;
          if (fs::is_empty(p, error))
            fs::remove(p, error);
        }

      const fs::path manifest = folder / manifest_name;
      HeldFolder     held;
      held.folder  = folder;
      held.lock_fd = fd;
      if (!fresh)
        held.listed = read_manifest(manifest);
      held.manifest_fd =
        ::open(manifest.c_str(),
               O_WRONLY | O_CREAT | O_APPEND | (fresh ? O_TRUNC : 0),
               0644);
      if (held.manifest_fd < 0)
        {
          ::close(fd);
          return named(directory) + ": its manifest (" + manifest_name +
                 ") cannot be written (" + std::strerror(errno) + ")";
        }
      if (fresh || fs::file_size(manifest) == 0)
        append(
          held.manifest_fd,
          std::string(manifest_head).substr(0, std::strlen(manifest_head) - 1));
      held_folders().push_back(std::move(held));

      if (LogSink *log = run_log(); log != nullptr && !log->file.is_open())
        {
          record(folder / "log.txt", false);
          log->file.open(folder / "log.txt",
                         fresh ? std::ios::trunc : std::ios::app);
          log->file << (fresh ? "" : "\n--- restart ---\n") << log->held
                    << std::flush;
          log->held.clear();
        }
      if (!clearing.kept.empty())
        std::cout << "Note: " << named(directory) << " keeps "
                  << clearing.kept.size()
                  << (clearing.kept.size() == 1 ? " entry" : " entries")
                  << " that no run wrote (" << kept_list(clearing)
                  << "); a run removes only the files it wrote itself"
                  << std::endl;
      return "";
    }

    /** What take() would refuse, checked without changing anything. */
    std::string
    check(const std::string &directory, const bool fresh)
    {
      if (std::string why = unusable(directory, false); !why.empty())
        return why;
      if (!fs::exists(directory))
        return "";
      const fs::path folder = fs::canonical(directory);
      Clearing       clearing;
      if (std::string why = inspect(folder, directory, fresh, clearing);
          !why.empty())
        return why;
      const fs::path lock = folder / lock_name;
      const int      fd   = ::open(lock.c_str(), O_RDONLY);
      if (fd < 0)
        return "";
      const bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
      ::close(fd);
      return free ? "" : in_use(directory, lock);
    }
  } // namespace

  WriteFailure::WriteFailure(const std::string &message)
    : std::runtime_error(message)
  {}

  void
  start_run_log()
  {
    if (!writing_rank())
      return;
    if (run_log() != nullptr)
      return;
    run_log() = new LogSink;
    std::cout.rdbuf(new LogTee(std::cout.rdbuf(), *run_log()));
    std::cerr.rdbuf(new LogTee(std::cerr.rdbuf(), *run_log()));
  }

  namespace
  {
    /** InputError(@p why of rank 0) on every rank, if rank 0 has one. */
    void
    refuse_on_every_rank(const std::string &why)
    {
      const std::string all = Utilities::MPI::broadcast(MPI_COMM_WORLD, why, 0);
      if (!all.empty())
        throw InputError(all);
    }
  } // namespace

  void
  prepare_run_directory(const std::string &directory, const bool fresh)
  {
    // rank 0 makes the folder; every rank learns whether it could
    refuse_on_every_rank(writing_rank() ? take(directory, fresh) : "");
  }

  void
  check_run_directory(const std::string &directory, const bool fresh)
  {
    refuse_on_every_rank(writing_rank() ? check(directory, fresh) : "");
  }

  bool
  is_run_directory(const std::string &directory)
  {
    return fs::exists(fs::path(directory) / lock_name);
  }

  void
  record_run_file(const std::string &file)
  {
    if (writing_rank())
      record(normal(file), false);
  }

  void
  write_run_file(const std::string &file, const std::string &content)
  {
    const std::string tmp = file + ".tmp";
    record_run_file(file);
    record_run_file(tmp);
    const auto fail = [&](const int error) {
      ::unlink(tmp.c_str());
      throw WriteFailure(
        "'" + file + "' cannot be written (" + std::strerror(error) +
        (error == ENOSPC || error == EFBIG || error == EDQUOT ?
           ": the disk is full or a file size limit is reached" :
           "") +
        "); the partial file was removed, and every file written before "
        "is complete");
    };
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0)
      fail(errno);
    for (std::size_t done = 0; done < content.size();)
      {
        const ssize_t n =
          ::write(fd, content.data() + done, content.size() - done);
        if (n < 0 && errno == EINTR)
          continue;
        if (n <= 0)
          {
            const int error = n < 0 ? errno : ENOSPC;
            ::close(fd);
            fail(error);
          }
        done += n;
      }
    if (::close(fd) != 0)
      fail(errno);
    if (::rename(tmp.c_str(), file.c_str()) != 0)
      fail(errno);
  }

  std::string
  no_room_for(const std::string &folder,
              const double       bytes,
              const double       largest)
  {
    std::ostringstream why;
    struct statvfs     disk;
    if (::statvfs(folder.c_str(), &disk) == 0)
      {
        const double free = static_cast<double>(disk.f_bavail) *
                            static_cast<double>(disk.f_frsize);
        if (free < bytes)
          why << "the disk holding '" << folder << "' has " << free
              << " bytes free, and it needs about " << bytes;
      }
    struct rlimit limit;
    if (why.str().empty() && ::getrlimit(RLIMIT_FSIZE, &limit) == 0 &&
        limit.rlim_cur != RLIM_INFINITY &&
        static_cast<double>(limit.rlim_cur) < largest)
      why << "the file size limit is " << limit.rlim_cur
          << " bytes ('ulimit -f'), and a file needs about " << largest;
    return why.str();
  }

  void
  write_report(const std::string &file, const std::string &content)
  {
    if (writing_rank())
      write_run_file(file, content);
  }

  void
  remove_run_file(const std::string &file)
  {
    if (!writing_rank())
      return;
    std::string       relative;
    const fs::path    p = normal(file);
    const HeldFolder *h = holder_of(p, relative);
    if (h != nullptr && h->listed.count(relative) > 0)
      {
        std::error_code error;
        fs::remove(p, error);
      }
  }
} // namespace Suture
