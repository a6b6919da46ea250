#include "platform/output/output_paths.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <unistd.h>

#include "platform/host/input_error.hpp"

namespace orbvp::output_paths {
namespace fs = std::filesystem;
namespace {

const std::string kTmp = ".orbvp-tmp.", kOld = ".orbvp-old.", kLock = ".orbvp-lock";

// ".NAME<tag>PID" -> NAME and PID; false when `entry` is not such a name.
bool parse_temporary(const std::string& entry, const std::string& tag, std::string& name, long& pid) {
    const auto at = entry.rfind(tag);
    if (entry.size() < 2 || entry[0] != '.' || at == std::string::npos || at < 1) return false;
    const std::string digits = entry.substr(at + tag.size());
    if (digits.empty() || !std::all_of(digits.begin(), digits.end(), ::isdigit) || digits.size() > 9) return false;
    name = entry.substr(1, at - 1);
    pid = std::stol(digits);
    return true;
}

bool process_gone(long pid) { return pid != ::getpid() && ::kill(pid_t(pid), 0) != 0 && errno == ESRCH; }

}  // namespace

fs::path normalized(const std::string& given) {
    if (given.empty()) throw InputError("output path is empty");
    fs::path p = fs::path(given).lexically_normal();
    std::string s = p.string();
    while (s.size() > 1 && s.back() == '/') s.pop_back();
    return s.empty() ? fs::path(".") : fs::path(s);
}

void check_not_root_or_cwd(const fs::path& target) {
    std::error_code ec;
    const fs::path t = fs::weakly_canonical(fs::absolute(target), ec);
    if (ec) throw InputError(target.string() + ": cannot resolve the output path (" + ec.message() + ")");
    if (t == t.root_path())
        throw InputError(target.string() + ": is the root folder; give a folder of its own, e.g. -o out/run1");
    const fs::path cwd = fs::weakly_canonical(fs::current_path(), ec);
    const auto mismatch = std::mismatch(t.begin(), t.end(), cwd.begin(), cwd.end());
    if (!ec && mismatch.first == t.end())
        throw InputError(target.string() +
                         ": is the current folder or contains it; orbvp replaces its output "
                         "folder whole, so give a folder of its own, e.g. -o out/run1");
}

std::vector<fs::path> make_parents(const fs::path& target) {
    std::vector<fs::path> missing;
    const fs::path abs = fs::absolute(target);
    std::error_code ec;
    for (fs::path p = abs.parent_path(); !p.empty() && !fs::exists(fs::symlink_status(p, ec)); p = p.parent_path()) {
        missing.push_back(p);
        if (p == p.root_path()) break;
    }
    std::reverse(missing.begin(), missing.end());
    std::vector<fs::path> created;
    for (const auto& p : missing) {
        if (!fs::create_directory(p, ec) && ec) {
            remove_created(created);
            throw InputError(p.string() + ": cannot create the output's folder (" + ec.message() + ")");
        }
        created.push_back(p);
    }
    const fs::path parent = abs.parent_path();
    if (!fs::is_directory(parent, ec)) throw InputError(parent.string() + ": is not a folder, cannot hold the output");
    return created;
}

void remove_created(const std::vector<fs::path>& created) {
    std::error_code ec;
    for (auto it = created.rbegin(); it != created.rend(); ++it) fs::remove(*it, ec);  // only removes empty folders
}

fs::path staging_path(const fs::path& target) {
    return target.parent_path() / ("." + target.filename().string() + kTmp + std::to_string(::getpid()));
}

fs::path old_path(const fs::path& target) {
    return target.parent_path() / ("." + target.filename().string() + kOld + std::to_string(::getpid()));
}

fs::path lock_path(const fs::path& target) { return target.parent_path() / ("." + target.filename().string() + kLock); }

bool is_lock_name(const std::string& entry) {
    return entry.size() > kLock.size() && entry[0] == '.' &&
           entry.compare(entry.size() - kLock.size(), kLock.size(), kLock) == 0;
}

void remove_stale(const fs::path& folder, const std::string& marker) {
    std::error_code ec;
    const fs::path dir = folder.empty() ? fs::path(".") : folder;
    std::vector<fs::path> entries;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) entries.push_back(it->path());
    for (const auto& e : entries) {
        std::string name;
        long pid = 0;
        const std::string entry = e.filename().string();
        const bool tmp = parse_temporary(entry, kTmp, name, pid);
        const bool old = !tmp && parse_temporary(entry, kOld, name, pid);
        if ((!tmp && !old) || !process_gone(pid)) continue;
        const bool is_dir = fs::is_directory(fs::symlink_status(e, ec));
        if (is_dir && !fs::is_regular_file(e / marker, ec)) continue;  // not a tree orbvp wrote
        if (old && !fs::exists(fs::symlink_status(dir / name, ec))) {
            fs::rename(e, dir / name, ec);  // the earlier output goes back where it was
            continue;
        }
        fs::remove_all(e, ec);
    }
}

std::vector<std::string> tree(const fs::path& folder) {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(folder))
        out.push_back(e.path().lexically_relative(folder).string());
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace orbvp::output_paths
