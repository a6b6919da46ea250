#include "platform/sweep/slurm_options.hpp"

#include <regex>

namespace orbvp {

SlurmOptions SlurmOptions::overridden_by(const SlurmOptions& over) const {
    SlurmOptions o = *this;
    if (!over.partition.empty()) o.partition = over.partition;
    if (!over.account.empty()) o.account = over.account;
    if (!over.time.empty()) o.time = over.time;
    if (over.cpus_per_task > 0) o.cpus_per_task = over.cpus_per_task;
    o.sbatch_args.insert(o.sbatch_args.end(), over.sbatch_args.begin(), over.sbatch_args.end());
    return o;
}

std::string slurm_option_problem(const std::string& field, const std::string& value) {
    if (field == "partition" || field == "account") {
        // Slurm's names (a partition may be a comma-separated list): no spaces, no line breaks,
        // nothing that would end the #SBATCH line.
        static const std::regex name("[A-Za-z0-9_.,+-]{1,128}");
        if (!std::regex_match(value, name))
            return field + ": '" + value + "': expected a Slurm " + field + " name (letters, digits, _ . , + -)";
    } else if (field == "time") {
        // sbatch --time's forms: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S, or UNLIMITED.
        static const std::regex t(
            "UNLIMITED|INFINITE|[0-9]{1,7}(:[0-9]{1,2}){0,2}|[0-9]{1,4}-[0-9]{1,2}(:[0-9]{1,2}){0,2}");
        if (!std::regex_match(value, t))
            return "time: '" + value + "': expected minutes, M:S, H:M:S, D-H, D-H:M or D-H:M:S (sbatch --time)";
    } else if (field == "sbatch_args") {
        if (value.empty() || value[0] != '-' || value.find_first_of(std::string("\n\r\0", 3)) != std::string::npos)
            return "sbatch_args: '" + value + "': expected an sbatch option (-x or --name=value), one per entry";
        // orbvp sets these itself: the array, where logs go, the folder, waiting, the job id's form.
        static const std::regex own("(--array|--output|--chdir|--wait|--parsable)(=.*)?|-[aoDW].*");
        if (std::regex_match(value, own))
            return "sbatch_args: '" + value +
                   "': orbvp sets the array, --output, --chdir, --wait and --parsable itself";
    }
    return "";
}

std::string SlurmOptions::problem() const {
    for (const auto& [field, value] :
         {std::pair<const char*, const std::string*>{"partition", &partition}, {"account", &account}, {"time", &time}})
        if (!value->empty())
            if (std::string why = slurm_option_problem(field, *value); !why.empty()) return why;
    if (cpus_per_task < 0 || cpus_per_task > 1024)
        return "cpus_per_task: " + std::to_string(cpus_per_task) + ": expected 1 to 1024";
    for (const auto& a : sbatch_args)
        if (std::string why = slurm_option_problem("sbatch_args", a); !why.empty()) return why;
    return "";
}

std::vector<std::string> SlurmOptions::sbatch_arguments() const {
    std::vector<std::string> a;
    if (!partition.empty()) a.push_back("--partition=" + partition);
    if (!account.empty()) a.push_back("--account=" + account);
    if (!time.empty()) a.push_back("--time=" + time);
    if (cpus_per_task > 0) a.push_back("--cpus-per-task=" + std::to_string(cpus_per_task));
    a.insert(a.end(), sbatch_args.begin(), sbatch_args.end());
    return a;
}

}  // namespace orbvp
