#include "app/rerun_manifest.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "app/scene_writer.h"
#include "core/fingerprint.h"
#include "io/warp_json.h"

namespace ib {

namespace {

// What every frame depends on: the program, canvas, frames, seed, method and outputs.
std::string options_hash(const Scene& scene, const std::string& version) {
    const OutputOptions& o = scene.output;
    Fingerprint f;
    f.add(version).add(std::to_string(scene.width) + "x" + std::to_string(scene.height));
    f.add(scene.first_frame).add(scene.last_frame);
    f.add(settings_json(scene));  // every row of the parameter table: seed, strategy, parameters, PNG options
    f.add(std::string(o.svg ? "svg" : "") + (o.json ? "json" : "") + (o.png ? "png" : ""));
    const FrameNaming n = frame_naming(o);
    f.add(n.prefix).add(n.digits ? long(*n.digits) : -1L).add(n.suffix);
    return f.hex();
}

// What a job's frames [a, b] are made from: in every layer, the keys shown
// in it and the intervals whose inbetweens fall in it, with their keys.
std::string job_hash(const Scene& scene, long a, long b) {
    Fingerprint f;
    for (size_t l = 0; l < scene.layers.size(); ++l) {
        const LayerTrack& t = scene.layers[l];
        f.add(long(l)).add(t.name);
        for (size_t k = 0; k < t.keys.size(); ++k)
            if (t.keys[k].frame >= a && t.keys[k].frame <= b) f.add(t.keys[k].frame).add(key_drawing_json(scene, t, k));
        for (size_t i = 0; i < t.intervals.size(); ++i) {
            const long f0 = t.keys[i].frame, f1 = t.keys[i + 1].frame;
            if (f1 - f0 < 2 || f0 + 1 > b || f1 - 1 < a) continue;
            const IntervalSpec& iv = t.intervals[i];
            f.add("interval").add(long(i)).add(f0).add(f1).add(spacing_json(iv.spacing));
            f.add(iv.hold ? "hold" : "").add(iv.allow_outside ? "outside" : "").add(iv.require_unit ? "unit" : "");
            f.add(iv.lattice ? interval_lattice_json(iv) : "");
            f.add(key_drawing_json(scene, t, i)).add(key_drawing_json(scene, t, i + 1));
        }
    }
    return f.hex();
}

}  // namespace

RerunManifest scene_manifest(const Scene& scene, const std::vector<FarmJob>& jobs, const std::string& version) {
    RerunManifest m;
    m.options = options_hash(scene, version);
    for (const FarmJob& j : jobs) m.jobs.push_back({j.first_frame, j.last_frame, job_hash(scene, j.first_frame, j.last_frame)});
    return m;
}

std::string manifest_path(const OutputOptions& output) {
    return (std::filesystem::path(output.directory) / ("." + output.name + ".manifest.json")).string();
}

std::string manifest_json(const RerunManifest& m) {
    nlohmann::ordered_json j{{"format", "inbetween-manifest"}, {"version", 1}, {"options", m.options}};
    j["jobs"] = nlohmann::ordered_json::array();
    for (const ManifestJob& job : m.jobs)
        j["jobs"].push_back({{"frames", {job.first_frame, job.last_frame}}, {"inputs", job.inputs}});
    return j.dump(1) + "\n";
}

std::optional<RerunManifest> parse_manifest(const std::string& text) {
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    try {
        if (j.is_discarded() || j.value("format", "") != "inbetween-manifest" || j.value("version", 0) != 1)
            return std::nullopt;
        RerunManifest m;
        m.options = j.at("options").get<std::string>();
        for (const nlohmann::json& job : j.at("jobs"))
            m.jobs.push_back({job.at("frames").at(0).get<long>(), job.at("frames").at(1).get<long>(),
                              job.at("inputs").get<std::string>()});
        return m;
    } catch (const nlohmann::json::exception&) {
        return std::nullopt;  // not one this version wrote: every frame is made
    }
}

FrameSet changed_frames(const RerunManifest& now, const std::optional<RerunManifest>& before,
                        const std::function<bool(long frame)>& frame_files_exist) {
    std::vector<FrameSpan> spans;
    for (const ManifestJob& job : now.jobs) {
        bool same = before && before->options == now.options;
        if (same) {
            same = false;
            for (const ManifestJob& old : before->jobs)
                same |= old.first_frame == job.first_frame && old.last_frame == job.last_frame && old.inputs == job.inputs;
        }
        for (long f = job.first_frame; same && f <= job.last_frame; ++f) same = frame_files_exist(f);
        if (!same) spans.push_back({job.first_frame, job.last_frame, 1});
    }
    return FrameSet::of_spans(std::move(spans)).value_or(FrameSet(FrameRange{0, -1}));
}

}  // namespace ib
