// Comparing temporal strategies on one scene and seed (paper Sec. 4.4,
// Fig. 10), with the cross-fade of Even et al. 2023 as a baseline.
#pragma once

#include <string>
#include <vector>

#include "app/sequence.h"
#include "metrics/plot.h"

namespace ib {

// "Δd,Δa,β[,sync]" or "crossfade".
struct EvaluatedStrategy {
    std::string label;
    bool crossfade = false;
    Strategy strategy;
};

// Parses "0,0,0;3,3,0.05;crossfade"; throws a Usage error on a bad item.
std::vector<EvaluatedStrategy> parse_strategy_list(const std::string& text);

// The cross-fade baseline's metrics: at t, every key-1 stroke warped forward
// with width x (1-t) and every key-2 stroke warped backward with width x t.
// Strokes count fully in E_d (a faint stroke is still a stroke: ghosting).
std::vector<MetricsRow> crossfade_rows(const Scene& scene);

// Runs every strategy; same scene, same seed.
std::vector<PlotSeries> evaluate_strategies(const Scene& scene, const std::vector<EvaluatedStrategy>& strategies,
                                            const RunRequest& options);

// Inbetween and key rows of a run, by frame then layer.
std::vector<MetricsRow> all_rows(const PlotSeries& s);

// The summary table: mean, median and 95th percentile per metric per strategy.
std::string summary_table(const std::vector<PlotSeries>& runs);

}  // namespace ib
