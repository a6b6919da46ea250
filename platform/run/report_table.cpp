#include "platform/run/report_table.hpp"

#include <cstdio>

namespace orbvp {

std::string ReportTable::markdown_row(const nlohmann::json& row) const {
    std::string line = "|";
    for (const Column& c : columns_) {
        std::string cell;
        if (c.text) {
            cell = c.text(row);
        } else if (row.contains(c.key) && row[c.key].is_number() && !c.format.empty()) {
            char buf[64];
            std::snprintf(buf, sizeof buf, c.format.c_str(), row[c.key].get<double>());
            cell = buf;
        } else if (row.contains(c.key) && row[c.key].is_string()) {
            cell = row[c.key].get<std::string>();
        } else if (row.contains(c.key) && !row[c.key].is_null()) {
            cell = row[c.key].dump();
        }
        line += cell.empty() ? " |" : " " + cell + " |";
    }
    return line + "\n";
}

std::string ReportTable::markdown() const {
    std::string head = "|", rule = "|";
    for (const Column& c : columns_) {
        head += " " + c.header + " |";
        rule += c.format.empty() ? "---|" : "---:|";
    }
    std::string out = head + "\n" + rule + "\n";
    for (const auto& row : rows_) out += markdown_row(row);
    return out;
}

}  // namespace orbvp
