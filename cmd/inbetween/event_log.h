// What a command tells its caller on stderr (docs/cli.md, "Log"): lines for
// a person by default, or with --log json one JSON object per line (NDJSON)
// for a farm dashboard or a CI step: start, frame, warning, error, summary.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "core/diagnostics.h"
#include "core/error.h"

namespace ib::cli {

class EventLog {
public:
    // `quiet` and `verbose` apply to the lines for a person only.
    EventLog(bool json, bool quiet, bool verbose) : json_(json), quiet_(quiet), verbose_(verbose) {}

    bool json() const { return json_; }
    // The command begins (JSON only).
    void start(const std::string& command, const std::vector<std::string>& inputs, int threads);
    // A frame's files are staged; they land with the run (JSON only).
    void frame(long frame, const std::vector<std::string>& files, double ms, const std::vector<std::string>& review);
    // --changed-only: the farm jobs (intervals) made again, of `jobs`.
    void changed(const std::vector<size_t>& changed, size_t jobs);
    // `check`: what differs ("frame_0012.svg", "differs: ..."; "bound E_d_max", "broken: ...").
    void difference(const std::string& what, const std::string& text);
    // --stats: a line of counts and timings ("stats" event; not reproducible).
    void stats(const std::string& text);
    // After a success: each warning (and with --verbose, each note).
    void warnings(const Warnings& w);
    // The run's review: one line for a person, or a "review" event.
    void review(const std::string& summary, const std::vector<long>& frames,
                const std::vector<std::vector<std::string>>& reasons);
    // A failure: `e`'s one line, or an "error" event.
    void error(const Error& e, int exit_code);
    void failure(const std::string& kind, const std::string& text, int exit_code);  // not an ib::Error
    // The command ends (JSON only): exit code, files written, time taken.
    void summary(int exit_code, size_t files);

private:
    void emit(const std::string& line) const;
    bool json_, quiet_, verbose_;
    std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
};

}  // namespace ib::cli
