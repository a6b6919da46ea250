// A table of figures read from reports, printed as Markdown or given as JSON rows: its columns
// are defined once, so both outputs of a command (`orbvp explain`, `orbvp diff`) carry the
// same keys and values.
#pragma once
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace orbvp {

class ReportTable {
public:
    struct Column {
        std::string key;     // the row's JSON key
        std::string header;  // the Markdown header
        std::string format;  // printf format of a number ("%.3f"); "" for text (left-aligned)
        // The Markdown cell from the whole row, when it is more than the key's value.
        std::function<std::string(const nlohmann::json& row)> text = nullptr;
    };

    explicit ReportTable(std::vector<Column> columns) : columns_(std::move(columns)) {}
    void add(nlohmann::json row) { rows_.push_back(std::move(row)); }
    const nlohmann::json& rows() const { return rows_; }
    bool empty() const { return rows_.empty(); }
    // The header, the alignment row and one line per row; a null or missing value is an empty cell.
    std::string markdown() const;
    // One row's line alone (for a total row printed under the table).
    std::string markdown_row(const nlohmann::json& row) const;

private:
    std::vector<Column> columns_;
    nlohmann::json rows_ = nlohmann::json::array();
};

}  // namespace orbvp
