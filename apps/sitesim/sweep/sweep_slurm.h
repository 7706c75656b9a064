#pragma once
// `sweep --slurm`: the sweep as a ready Slurm submission script, a job array
// of shards and the merge as a job that depends on the whole array.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sitesim::cli {

/// What the script runs; every path absolute (the jobs run on other nodes).
struct SlurmSweep {
  std::string binary;             ///< this sitesim
  std::string version;            ///< its version, named in the script's comment
  std::string scenario;           ///< the scenario file
  std::vector<std::string> sets;  ///< the --set specs as given
  int replications = 1;
  std::optional<std::uint64_t> seed;  ///< --seed, when given
  std::string out_dir;  ///< the shared output directory (shards' runs/ and the merged files)
  std::string job_name;
  std::size_t runs = 0;   ///< the sweep's runs (as --list-runs counts them)
  std::size_t tasks = 0;  ///< array tasks, 1 <= tasks <= runs: task K runs shard K/tasks
};

/// `text` as one bash word: in single quotes, a ' written as '\''.
std::string shell_quote(const std::string& text);

/// The bash script that, run once on a login node, submits the array (each
/// task `sweep --shard K/T --resume`) and the merge into the same directory
/// (`--dependency=afterok` on the array). Throws UsageError for a path or
/// value holding a newline (it could end the script's here-document).
std::string slurm_script(const SlurmSweep& sweep);

}  // namespace sitesim::cli
