// What a Slurm sweep asks of the cluster: the spec's `slurm:` section
//   slurm: {partition: batch, account: vision, time: "0:30:00", cpus_per_task: 2,
//           sbatch_args: ["--qos=low", "--mem=2G"]}
// and `orbvp sweep --partition/--account/--time/--cpus-per-task/--sbatch-arg`, which override it
// field by field (extra arguments add to the spec's). They go on sbatch's command line, never
// through a shell, where they also win over the user's SBATCH_* environment variables (which a
// job script's #SBATCH lines would not).
#pragma once
#include <string>
#include <vector>

namespace orbvp {

struct SlurmOptions {
    std::string partition, account, time;  // "" = the cluster's default
    int cpus_per_task = 0;                 // 0 = the cluster's default; a task runs this many points at once
    std::vector<std::string> sbatch_args;

    bool empty() const {
        return partition.empty() && account.empty() && time.empty() && cpus_per_task == 0 && sbatch_args.empty();
    }
    // The fields `over` sets replace these; its extra arguments follow these.
    SlurmOptions overridden_by(const SlurmOptions& over) const;
    // "" when the options are usable, else what is wrong ("time: ...").
    std::string problem() const;
    // sbatch's arguments for the set fields, in a fixed order, then the extra ones.
    std::vector<std::string> sbatch_arguments() const;
};

// What is wrong with one field's value, "" when it is usable.
std::string slurm_option_problem(const std::string& field, const std::string& value);

}  // namespace orbvp
