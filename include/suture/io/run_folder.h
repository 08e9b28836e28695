#ifndef suture_io_run_folder_h
#define suture_io_run_folder_h

#include <stdexcept>
#include <string>

/**
 * A run owns its folder <Output/Directory>/<Run name>/ and nothing else in
 * it: it locks the folder against a second live run, and it lists every
 * file it writes there, before writing it, in the folder's manifest
 * (.suture-manifest).  A fresh run removes exactly the files of that list
 * (an earlier run's) and keeps everything else, saying so; it never
 * overwrites a file that is not on the list.  Every file is written to a
 * temporary name and renamed, so that a reader, a killed run or a full
 * disk never leaves half a file; and the run keeps log.txt, a copy of
 * everything the console shows.
 */
namespace Suture
{
  /**
   * A file could not be written (a full disk, a file size limit, an I/O
   * error): what names the file.  The partial file is removed; the run
   * ends with exit code 3 and keeps every complete file (and checkpoint)
   * it wrote before.
   */
  class WriteFailure : public std::runtime_error
  {
  public:
    explicit WriteFailure(const std::string &message);
  };

  /**
   * Copy rank 0's std::cout and std::cerr into a log from here on; the
   * text is held in memory until a run folder exists (prepare_run_directory)
   * and then written to its log.txt, and everything after it too.  Call
   * once, at the start of main.
   */
  void
  start_run_log();

  /**
   * Make @p directory the run folder, on rank 0; collective.  Creates it
   * (if needed) and checks that it is writable; takes its lock
   * (.suture-lock, holding the pid: a second live run in the folder is
   * refused, a killed run's lock is free again); when @p fresh, removes
   * the files the folder's manifest lists (an earlier run's) and keeps,
   * and names, every other entry; and writes the run log to its log.txt
   * (appended to when not @p fresh, a restart).  A folder that holds
   * entries but no lock was not made by this program and is refused, and
   * so is a run folder whose old files cannot all be removed (nothing is
   * removed then).  A folder inside one this process already holds (a
   * study's runs) is only created, and listed in the holder's manifest.
   * Throws InputError naming the Output entries, on every rank, when the
   * folder cannot be the run's.
   */
  void
  prepare_run_directory(const std::string &directory, bool fresh = true);

  /**
   * What prepare_run_directory(@p directory, @p fresh) would refuse,
   * checked the same way without taking, clearing or leaving anything
   * (suture --check); collective, throws the same InputError.
   */
  void
  check_run_directory(const std::string &directory, bool fresh = true);

  /**
   * Whether @p directory holds a run's lock (.suture-lock): a folder a run
   * of this program made.
   */
  bool
  is_run_directory(const std::string &directory);

  /**
   * List @p file, which this process or another rank is about to write, in
   * the manifest of the run folder that holds it (rank 0; nothing on the
   * other ranks or for a file outside every run folder this process
   * holds).  Throws InputError when @p file exists and is not on the list:
   * a file the run did not write is never overwritten.
   */
  void
  record_run_file(const std::string &file);

  /**
   * Write @p content to @p file on this rank: recorded (record_run_file),
   * written to a temporary name beside it and renamed.  On failure the
   * partial file is removed and WriteFailure names @p file.
   */
  void
  write_run_file(const std::string &file, const std::string &content);

  /**
   * Why @p folder cannot take files of @p bytes in all, the largest of
   * @p largest bytes (its file system's free space, this process's file
   * size limit), or empty if it can: for the writers that cannot fail
   * cleanly on a full disk (p4est's checkpoint meshes).
   */
  std::string
  no_room_for(const std::string &folder, double bytes, double largest);

  /** write_run_file() on rank 0 (the reports that every rank computes). */
  void
  write_report(const std::string &file, const std::string &content);

  /**
   * Remove @p file if the run folder's manifest lists it (a file of an
   * earlier increment, a superseded checkpoint); a file that no run wrote
   * is kept.  Rank 0.
   */
  void
  remove_run_file(const std::string &file);
} // namespace Suture

#endif
