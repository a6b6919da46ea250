// Reading an input file someone else wrote (scenario, parameter file, spec, technology file,
// BRIEF pattern, image): only a regular file of bounded size is read. A folder, a device
// (/dev/zero would never end), a FIFO (opening one blocks) or a socket is refused by what it is,
// before it is opened.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "tlm/config/param_set.hpp"

namespace orbvp {

// A bad input file, a ParamError (exit 2) whose parts a caller may put in its own words:
// what() is "file:line: 'key': problem", without the line or the key when there is none.
class FileError : public ParamError {
public:
    FileError(const std::string& file, int line, const std::string& key, const std::string& problem);
    std::string file, key, problem;
    int line;  // 1-based, 0 for the whole file
};

// What keeps `path` from being read as an input file, "" for none: "no such <what>" (`what`
// names the kind of file: "scenario file"), "is a folder" (a device, a FIFO, a socket), "cannot
// read (the system's reason)".
std::string input_file_problem(const std::string& path, const std::string& what);

// The bytes of `path`, or a FileError saying what is wrong: input_file_problem's answer, or more
// than `max_bytes`.
std::string read_input_file(const std::string& path, const std::string& what, std::uintmax_t max_bytes);
std::vector<unsigned char> read_input_bytes(const std::string& path, const std::string& what, std::uintmax_t max_bytes);

}  // namespace orbvp
