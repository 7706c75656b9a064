#pragma once
// A directory of output files replaced as a whole (docs/cli.md "Output
// files"): every file is written into a fresh staging directory beside DIR,
// which is swapped in by commit(). A reader of DIR sees the complete old set
// or the complete new set, never a mix; a second sitesim writing into the
// same DIR at the same time is refused.

#include <string>
#include <vector>

namespace sitesim::cli {

class OutputSet {
 public:
  /// Prepares the set for `dir`: takes the lock on `.NAME.sitesim-lock`
  /// beside it (flock: the kernel releases it when the process dies, so a
  /// killed run never blocks the next one; the file stays), checks that an
  /// existing DIR holds only entries named in `owned` (what this command
  /// writes; replaced) or `carried` (kept: hard-linked into the new set),
  /// removes staging leftovers of a killed earlier run (only directories
  /// holding the marker `.sitesim-staging`), and creates the marked staging
  /// directory `DIR.tmp-XXXXXX`. Until commit(), SIGTERM, SIGINT and SIGHUP
  /// remove the staging directory before the process ends. Throws std::runtime_error
  /// naming `dir` (another process holds the lock, a foreign entry in DIR, an
  /// OS error with its reason). One set at a time per process: the signal
  /// cleanup names one staging directory.
  OutputSet(const std::string& dir, std::vector<std::string> owned,
            std::vector<std::string> carried = {});
  ~OutputSet();  ///< removes the staging directory unless committed; releases the lock
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  /// The staging directory: write the set's files here (or with write()).
  const std::string& staging() const { return staging_; }
  /// Writes `name` (a path relative to the set, e.g. "summary.json") into the staging directory.
  void write(const std::string& name, const std::string& content) const;
  /// How commit() swaps: `exchange` tries renameat2(RENAME_EXCHANGE) first;
  /// `renames` always uses the fallback (for tests of that path).
  enum class Swap { exchange, renames };
  /// Swaps the staging directory in as DIR (atomically with
  /// renameat2(RENAME_EXCHANGE) where the file system has it, else by two
  /// renames) and removes the old set. Signals wait until it is done. DIR is
  /// checked again first: an entry added to it during the run makes commit()
  /// throw, DIR is left as it is and the staged set is removed.
  void commit(Swap how = Swap::exchange);

 private:
  std::string user_dir_;  ///< DIR as the user gave it, for messages
  std::string dir_;       ///< DIR made absolute (symbolic links of DIR itself resolved)
  std::string staging_;
  std::string lock_path_;
  std::vector<std::string> owned_, carried_;
  int lock_fd_ = -1;
  bool committed_ = false;

  void lock();
  void refuse_non_directory() const;
  void check_existing(bool again = false) const;
  void remove_leftovers() const;
  void carry_over() const;
  void swap_in(Swap how);
  void release();
};

}  // namespace sitesim::cli
