// Warnings collected while working, printed by the caller (the library never
// writes to stderr itself). Each job owns one; the caller merges them.
// Each warning has a code, a short stable name a log reader can match
// (docs/cli.md, "Warning codes"), and its text for a person. Notes are
// details a user need not act on (what a reader knowingly left unused): the
// caller shows them only when asked (--verbose).
#pragma once

#include <set>
#include <string>
#include <vector>

namespace ib {

class Warnings {
public:
    // Records a warning; an identical text is kept once.
    void add(const std::string& code, const std::string& text) {
        if (!seen_.insert(text).second) return;
        list_.push_back(text);
        codes_.push_back(code);
    }
    // Records a note; an identical text is kept once.
    void note(const std::string& text) {
        if (seen_notes_.insert(text).second) notes_.push_back(text);
    }
    const std::vector<std::string>& list() const { return list_; }
    const std::vector<std::string>& codes() const { return codes_; }  // list()'s codes
    const std::vector<std::string>& notes() const { return notes_; }

private:
    std::vector<std::string> list_, codes_, notes_;
    std::set<std::string> seen_, seen_notes_;
};

}  // namespace ib
