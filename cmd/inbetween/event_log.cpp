#include "event_log.h"

#include <cstdio>

#include <nlohmann/json.hpp>

namespace ib::cli {

namespace {

const char* kind_name(ErrorKind kind) {
    switch (kind) {
        case ErrorKind::Usage: return "usage";
        case ErrorKind::Input: return "input";
        case ErrorKind::Output: return "output";
        case ErrorKind::Internal: return "internal";
        case ErrorKind::Limit: return "limit";
    }
    return "internal";
}

// One line; bytes that are not UTF-8 (a file name) become U+FFFD.
std::string line_of(const nlohmann::ordered_json& event) {
    return event.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

nlohmann::ordered_json event(const char* name) { return nlohmann::ordered_json{{"event", name}}; }

}  // namespace

void EventLog::emit(const std::string& line) const {
    std::fputs(line.c_str(), stderr);
    std::fflush(stderr);
}

void EventLog::start(const std::string& command, const std::vector<std::string>& inputs, int threads) {
    if (!json_) return;
    nlohmann::ordered_json e = event("start");
    e["command"] = command;
    e["inputs"] = inputs;
    e["threads"] = threads;
    emit(line_of(e));
}

void EventLog::frame(long frame, const std::vector<std::string>& files, double ms,
                     const std::vector<std::string>& review) {
    if (!json_) return;
    nlohmann::ordered_json e = event("frame");
    e["frame"] = frame;
    e["files"] = files;
    e["ms"] = ms;
    e["review"] = review;
    emit(line_of(e));
}

void EventLog::changed(const std::vector<size_t>& changed, size_t jobs) {
    if (!json_) {
        if (quiet_) return;
        std::string list;
        for (size_t i = 0; i < changed.size() && i < 12; ++i) list += (i ? ", " : ": ") + std::to_string(changed[i]);
        if (changed.size() > 12) list += " and " + std::to_string(changed.size() - 12) + " more";
        emit("inbetween: --changed-only: " + std::to_string(changed.size()) + " of " + std::to_string(jobs) +
             " intervals to make again" + list + "\n");
        return;
    }
    nlohmann::ordered_json e = event("changed");
    e["jobs"] = jobs;
    e["changed"] = changed;
    emit(line_of(e));
}

void EventLog::difference(const std::string& what, const std::string& text) {
    if (!json_) {
        if (!quiet_) emit("inbetween: check: " + what + " " + text + "\n");
        return;
    }
    nlohmann::ordered_json e = event("difference");
    e["what"] = what;
    e["text"] = text;
    emit(line_of(e));
}

void EventLog::stats(const std::string& text) {
    if (!json_) {
        emit("inbetween: " + text + "\n");
        return;
    }
    nlohmann::ordered_json e = event("stats");
    e["text"] = text;
    emit(line_of(e));
}

void EventLog::warnings(const Warnings& w) {
    for (size_t i = 0; i < w.list().size(); ++i) {
        if (!json_) {
            if (!quiet_) emit("inbetween: warning: " + w.list()[i] + "\n");
            continue;
        }
        nlohmann::ordered_json e = event("warning");
        e["code"] = w.codes()[i];
        e["text"] = w.list()[i];
        emit(line_of(e));
    }
    if (verbose_ && !quiet_ && !json_)
        for (const std::string& n : w.notes()) emit("inbetween: note: " + n + "\n");
}

void EventLog::review(const std::string& summary, const std::vector<long>& frames,
                      const std::vector<std::vector<std::string>>& reasons) {
    if (!json_) {
        if (!quiet_) emit("inbetween: " + summary + "\n");
        return;
    }
    nlohmann::ordered_json e = event("review");
    e["text"] = summary;
    e["frames"] = nlohmann::ordered_json::array();
    for (size_t i = 0; i < frames.size(); ++i)
        if (!reasons[i].empty()) e["frames"].push_back({{"frame", frames[i]}, {"reasons", reasons[i]}});
    emit(line_of(e));
}

void EventLog::error(const Error& err, int exit_code) {
    if (!json_) {
        emit(std::string("inbetween: ") + err.what() + "\n");
        return;
    }
    nlohmann::ordered_json e = event("error");
    e["kind"] = kind_name(err.kind());
    const FileLoc& loc = err.loc();
    e["file"] = loc.filename.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(loc.filename);
    std::string where;
    if (loc.line > 0) where = std::to_string(loc.line) + (loc.column > 0 ? ":" + std::to_string(loc.column) : "");
    else where = loc.pointer;
    e["location"] = where.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(where);
    e["text"] = err.message();
    e["exit"] = exit_code;
    emit(line_of(e));
}

void EventLog::failure(const std::string& kind, const std::string& text, int exit_code) {
    if (!json_) {
        emit("inbetween: " + text + "\n");
        return;
    }
    nlohmann::ordered_json e = event("error");
    e["kind"] = kind;
    e["file"] = nullptr;
    e["location"] = nullptr;
    e["text"] = text;
    e["exit"] = exit_code;
    emit(line_of(e));
}

void EventLog::summary(int exit_code, size_t files) {
    if (!json_) return;
    nlohmann::ordered_json e = event("summary");
    e["exit"] = exit_code;
    e["files"] = files;
    e["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    emit(line_of(e));
}

}  // namespace ib::cli
