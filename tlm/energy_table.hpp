#pragma once
// Technology data for the power model: per block, energy per activity event (pJ) and static
// power (mW), read from a YAML technology file:
//
//   technology: "name of the process / device"    # optional, free text
//   blocks:
//     ddr:
//       static_mw: 120.0                           # leakage + clocking, while the block exists
//       events:                                    # pJ per occurrence of each counter event
//         read_bytes: 15.0
//         write_bytes: 17.5
//       resources: {...}                           # optional, read by the resource model
//
// Other top-level keys are left for other readers of the same file (e.g. resource estimates).
// Any malformed entry throws TechnologyFileError naming the file, the line and the key.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace orbvp {

class TechnologyFileError : public std::runtime_error {
public:
    TechnologyFileError(const std::string& file, int line, const std::string& key, const std::string& what);
    const std::string& file() const { return file_; }
    int line() const { return line_; }  // 1-based, 0 when unknown
    const std::string& key() const { return key_; }

private:
    std::string file_;
    int line_;
    std::string key_;
};

struct BlockEnergy {
    double static_mw = 0.0;
    std::map<std::string, double> event_pj;  // event name -> pJ per event
};

class EnergyTable {
public:
    static EnergyTable load(const std::string& path);
    // source names the text in error messages (a file name, or e.g. "<test>").
    static EnergyTable parse(const std::string& yaml_text, const std::string& source);

    void set_static_mw(const std::string& block, double mw);
    void set_event_pj(const std::string& block, const std::string& event, double pj);

    bool has_block(const std::string& block) const { return blocks_.count(block) != 0; }
    const BlockEnergy& block(const std::string& name) const;  // throws std::out_of_range naming it
    std::vector<std::string> block_names() const;
    const std::string& technology() const { return technology_; }
    const std::string& source() const { return source_; }

private:
    std::string technology_;
    std::string source_ = "<built in code>";
    std::map<std::string, BlockEnergy> blocks_;
};

}  // namespace orbvp
