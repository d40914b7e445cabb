// One layer of a bundled sample prepared as synthesis sees it.
#pragma once

#include "app/scene.h"
#include "app/sequence.h"
#include "core/rng.h"
#include "support.h"
#include "synth/interval.h"

namespace ib::test {

struct SampleInterval {
    std::vector<Stroke> strokes[2];
    std::vector<Candidate> candidates[2];
    GridSpec grid;
    SynthesisParams params;

    KeyLayerInput key(int k) const { return {k, "key" + std::to_string(k + 1), &strokes[k], &candidates[k]}; }

    std::vector<FrameSynthesis> run(int inbetweens, uint64_t seed = 5, int threads = 1) const {
        std::vector<double> times;
        for (int f = 1; f <= inbetweens; ++f) times.push_back(double(f) / (inbetweens + 1));
        const IdentityWarp identity;
        return synthesize_interval(interval(identity), times, params, seed, {nullptr, threads, nullptr});
    }

    // The interval of the two keys, registered by `warp`.
    IntervalInput interval(const Warp& warp) const {
        IntervalInput in{key(0), key(1), {}, grid};
        in.registration.warp = &warp;
        return in;
    }
};

// The paper's literal rules (criterion, budget, no key fade) on synthesis
// parameters; candidates are generated with the parameters as given.
inline SynthesisParams with_paper_rules(SynthesisParams p) {
    p.rule = PaperRules::rule();
    p.key_fade = PaperRules::key_fade;
    return p;
}

inline SampleInterval load_sample_interval(const std::string& sample, const Strategy& strategy, bool paper = false) {
    SampleInterval s;
    Warnings w;
    if (paper) s.params = with_paper_rules(s.params);
    const Drawing a = read_drawing_file(source_path("samples/" + sample + "/key1.json"), w);
    const Drawing b = read_drawing_file(source_path("samples/" + sample + "/key2.json"), w);
    s.params.strategy = strategy;
    s.grid = GridSpec::for_canvas(a.width, a.height, s.params.density);
    const Drawing* d[2] = {&a, &b};
    for (int k = 0; k < 2; ++k) {
        s.strokes[k] = prepare_key_strokes(d[k]->layers.at(0).strokes, 4.0);
        for (size_t i = 0; i < s.strokes[k].size(); ++i) {
            auto c = generate_candidates({s.strokes[k][i], int(i)}, s.grid, s.params.density, s.params.candidates,
                                         hash_key({1, uint64_t(k), i}));
            s.candidates[k].insert(s.candidates[k].end(), c.begin(), c.end());
        }
    }
    return s;
}

}  // namespace ib::test
