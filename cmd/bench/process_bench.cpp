#include "process_bench.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "core/diagnostics.h"
#include "io/atomic_file.h"
#include "io/drawing_file.h"
#include "io/drawing_json.h"

namespace bench {

namespace {

namespace fs = std::filesystem;

struct Measure {
    double seconds = 0;
    long peak_kib = 0;
    bool ok = false;
};

// One child process, output discarded: its wall time and peak RSS.
Measure run_once(const std::vector<std::string>& argv) {
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const auto t0 = std::chrono::steady_clock::now();
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int null = ::open("/dev/null", O_WRONLY);
        ::dup2(null, 1);
        ::dup2(null, 2);
        ::execv(args[0], args.data());
        ::_exit(127);
    }
    int status = 0;
    rusage usage{};
    Measure m;
    if (pid < 0 || ::wait4(pid, &status, 0, &usage) != pid) return m;
    m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    m.peak_kib = usage.ru_maxrss;
    m.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    return m;
}

template <class T>
T median(std::vector<T> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? T{} : v[v.size() / 2];
}

// Medians over `reps` runs of each command, the commands interleaved run by
// run so that a slow spell of the machine falls on all of them (the output
// folder emptied before each).
std::vector<Measure> run_medians(const std::vector<std::vector<std::string>>& commands, const fs::path& out, int reps) {
    std::vector<std::vector<double>> seconds(commands.size());
    std::vector<std::vector<long>> peaks(commands.size());
    std::vector<Measure> result(commands.size());
    for (Measure& m : result) m.ok = true;
    for (int r = 0; r < reps; ++r)
        for (size_t c = 0; c < commands.size(); ++c) {
            fs::remove_all(out);
            const Measure m = run_once(commands[c]);
            result[c].ok = result[c].ok && m.ok;
            seconds[c].push_back(m.seconds);
            peaks[c].push_back(m.peak_kib);
        }
    fs::remove_all(out);
    for (size_t c = 0; c < commands.size(); ++c) {
        result[c].seconds = median(seconds[c]);
        result[c].peak_kib = median(peaks[c]);
    }
    return result;
}

struct Case {
    std::string label;
    std::vector<std::string> args;  // after the executable
};

// Sample 06's two keys (70 and 48 rough strokes) scaled onto a canvas 1024
// px wide, written as key1.json and key2.json into `folder`: a two-key
// pair with no lattice, registered by the run itself.
void write_pair_1024(const std::string& samples, const fs::path& folder) {
    fs::create_directories(folder);
    for (const char* name : {"key1.json", "key2.json"}) {
        ib::Warnings warnings;
        ib::Drawing d = ib::read_drawing_file(samples + "/06_table2/" + name, warnings);
        const double s = 1024.0 / d.width;
        d.width *= s;
        d.height *= s;
        for (ib::Layer& layer : d.layers)
            for (ib::Stroke& st : layer.strokes)
                for (ib::Vec2& p : st.points) p *= s;
        ib::write_file_atomic((folder / name).string(), ib::drawing_to_json(d));
    }
}

}  // namespace

int run_process_bench(const std::string& inbetween, const std::string& baseline, const std::string& samples, int reps) {
    const fs::path out = fs::temp_directory_path() / "inbetween_bench_process";
    const std::string k1 = samples + "/01_style/key1.json", k2 = samples + "/01_style/key2.json";
    const std::string s06 = samples + "/06_table2/scene.json";
    const fs::path pair = fs::temp_directory_path() / "inbetween_bench_pair_1024";
    write_pair_1024(samples, pair);
    const std::string p1 = (pair / "key1.json").string(), p2 = (pair / "key2.json").string();
    std::vector<Case> cases = {
        {"--version", {"--version"}},
        {"06_table2 SVG (46 inbetweens), -j 1", {s06, "-o", out.string(), "-q", "-j", "1"}},
        {"06_table2 SVG, -j 2", {s06, "-o", out.string(), "-q", "-j", "2"}},
        {"07_table2_large SVG (46 inbetweens), -j 1", {samples + "/07_table2_large/scene.json", "-o", out.string(), "-q", "-j", "1"}},
        {"07_table2_large SVG, -j 2", {samples + "/07_table2_large/scene.json", "-o", out.string(), "-q", "-j", "2"}},
        {"06_table2 SVG + PNG, -j 1", {s06, "-o", out.string(), "-q", "-j", "1", "--format", "svg,png"}},
        {"01_style -n 50, -j 1", {k1, k2, "-n", "50", "-o", out.string(), "-q", "-j", "1"}},
        {"01_style -n 1000, -j 1", {k1, k2, "-n", "1000", "-o", out.string(), "-q", "-j", "1"}},
        {"1024-px 70/48 pair -n 46, -j 1", {p1, p2, "-n", "46", "-o", out.string(), "-q", "-j", "1"}},
        {"1024-px 70/48 pair -n 46, -j 2", {p1, p2, "-n", "46", "-o", out.string(), "-q", "-j", "2"}},
    };
    // The Frite walk (1,081 key strokes), where ../shared/data is beside the samples.
    const fs::path walk = fs::path(samples) / ".." / ".." / "shared" / "data" / "frite" /
                          "richards-williams-front-walk" / "animated.xml";
    if (fs::is_regular_file(walk)) cases.push_back({"Frite walk, -j 2", {walk.string(), "-o", out.string(), "-q", "-j", "2"}});
    std::vector<std::string> bins = {inbetween};
    if (!baseline.empty()) bins.push_back(baseline);
    std::printf("inbetween_bench --process: medians of %d runs, one process each\n", reps);
    std::printf("%-40s", "case");
    for (size_t b = 0; b < bins.size(); ++b) std::printf(" %12s %12s", b ? "base ms" : "ms", b ? "base MiB" : "MiB");
    std::printf("\n");
    bool ok = true;
    for (const Case& c : cases) {
        std::printf("%-40s", c.label.c_str());
        std::vector<std::vector<std::string>> commands;
        for (const std::string& bin : bins) {
            commands.push_back({bin});
            commands.back().insert(commands.back().end(), c.args.begin(), c.args.end());
        }
        for (const Measure& m : run_medians(commands, out, reps)) {
            ok = ok && m.ok;
            std::printf(" %12.1f %12.1f", m.seconds * 1e3, double(m.peak_kib) / 1024.0);
        }
        std::printf("\n");
    }
    if (!ok) std::fprintf(stderr, "inbetween_bench: a run failed\n");
    return ok ? 0 : 1;
}

}  // namespace bench
