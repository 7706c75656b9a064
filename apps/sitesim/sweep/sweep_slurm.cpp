#include "sweep_slurm.h"

#include "cli_util.h"

namespace sitesim::cli {
namespace {

std::string checked(const std::string& text, const char* what) {
  if (text.find('\n') != std::string::npos || text.find('\r') != std::string::npos)
    throw UsageError(std::string("--slurm: ") + what +
                     " holds a line break, which a job script cannot carry");
  return shell_quote(text);
}

// One shard per array task; --resume makes a second submission run only
// what the first left missing (a failed or cancelled task).
std::string task_body(const SlurmSweep& s) {
  std::string cmd = "exec " + checked(s.binary, "the sitesim path") + " sweep " +
                    checked(s.scenario, "the scenario path");
  for (const auto& set : s.sets) cmd += " --set " + checked(set, "a --set value");
  cmd += " --replications " + std::to_string(s.replications);
  if (s.seed) cmd += " --seed " + std::to_string(*s.seed);
  cmd += " --jobs 1 --quiet --resume \\\n    --shard \"${SLURM_ARRAY_TASK_ID}/" +
         std::to_string(s.tasks) + "\" -o " + checked(s.out_dir, "the output directory");
  return "#!/bin/bash\n" + cmd + "\n";
}

std::string header(const SlurmSweep& s) {
  const std::string t = std::to_string(s.tasks), n = std::to_string(s.runs);
  return "#!/bin/bash\n"
         "# A sitesim sweep as a Slurm job array, written by `sitesim sweep --slurm` (sitesim " +
         s.version +
         ").\n"
         "# Run it once where you submit jobs (bash THIS_FILE). It submits\n"
         "#   - an array of " +
         t + " tasks: task K runs shard K/" + t + " of the sweep's " + n +
         " runs,\n"
         "#     writing one record per run into the output directory's runs/;\n"
         "#   - the merge into the same directory, which starts when every task has succeeded.\n"
         "# If a task fails or is cancelled, the merge is cancelled too: run this script again;\n"
         "# its tasks then run only the runs without a complete record (--resume).\n"
         "# Slurm's own logs go to OUT.logs/. Add site options (--time, --partition, --account) to "
         "both sbatch lines.\n"
         "set -euo pipefail\n";
}

}  // namespace

std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string slurm_script(const SlurmSweep& s) {
  const std::string out = checked(s.out_dir, "the output directory"),
                    name = checked(s.job_name, "the job name");
  std::string script = header(s) + "out=" + out + "\nmkdir -p \"$out.logs\"\n";
  script +=
      "array=$(sbatch --parsable --job-name=" + name + " --array=1-" + std::to_string(s.tasks) +
      " --cpus-per-task=1 \\\n    --output=\"$out.logs/%x-%A_%a.out\" <<'SITESIM_SHARD_TASK'\n" +
      task_body(s) + "SITESIM_SHARD_TASK\n)\n";
  script +=
      "merge=$(sbatch --parsable --job-name=" + checked(s.job_name + "-merge", "the job name") +
      " --dependency=afterok:\"${array%%;*}\" --kill-on-invalid-dep=yes \\\n"
      "    --output=\"$out.logs/%x-%j.out\" <<'SITESIM_MERGE_TASK'\n#!/bin/bash\nexec " +
      checked(s.binary, "the sitesim path") + " merge " + out + " -o " + out +
      " --quiet\nSITESIM_MERGE_TASK\n)\n";
  script += "echo \"submitted array job ${array%%;*} (" + std::to_string(s.tasks) +
            " tasks) and merge job ${merge%%;*}; results in $out\"\n";
  return script;
}

}  // namespace sitesim::cli
