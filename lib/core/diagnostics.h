// Warnings collected while working, printed by the caller (the library never
// writes to stderr itself). Each job owns one; the caller merges them.
#pragma once

#include <set>
#include <string>
#include <vector>

namespace ib {

class Warnings {
public:
    // Records a warning; an identical text is kept once.
    void add(const std::string& text) {
        if (seen_.insert(text).second) list_.push_back(text);
    }
    void merge(const Warnings& other) {
        for (const std::string& w : other.list_) add(w);
    }
    const std::vector<std::string>& list() const { return list_; }

private:
    std::vector<std::string> list_;
    std::set<std::string> seen_;
};

}  // namespace ib
