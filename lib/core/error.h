// Errors that travel up to main as exceptions, each carrying where it happened.
#pragma once

#include <stdexcept>
#include <string>

namespace ib {

// Where in an input file something went wrong: a line/column (SVG, XML,
// malformed JSON) or a JSON pointer (a JSON value of the wrong kind).
struct FileLoc {
    std::string filename;
    int line = 0;          // 1-based; 0 when unknown
    int column = 0;        // 1-based; 0 when unknown
    std::string pointer;   // RFC 6901 JSON pointer; empty when not JSON

    FileLoc() = default;
    FileLoc(std::string file, int line_ = 0, int column_ = 0, std::string pointer_ = {})
        : filename(std::move(file)), line(line_), column(column_), pointer(std::move(pointer_)) {}

    // "file:line:col", "file:line", "file:/json/pointer" or "file".
    std::string str() const;
};

// Exit-code families (docs/cli.md): what kind of failure an Error is.
enum class ErrorKind {
    Usage,     // bad command line or option value
    Input,     // an input file is missing, unreadable, malformed or invalid
    Output,    // an output file or folder could not be written
    Internal,  // a bug: an invariant did not hold
    Limit,     // a resource limit would be exceeded (memory, frames, sizes: docs/cli.md)
};

class Error : public std::runtime_error {
public:
    Error(ErrorKind kind, FileLoc loc, const std::string& message);
    Error(ErrorKind kind, const std::string& message);

    ErrorKind kind() const { return kind_; }
    const FileLoc& loc() const { return loc_; }
    const std::string& message() const { return message_; }

private:
    ErrorKind kind_;
    FileLoc loc_;
    std::string message_;
};

inline Error input_error(FileLoc loc, const std::string& message) {
    return Error(ErrorKind::Input, std::move(loc), message);
}

}  // namespace ib
