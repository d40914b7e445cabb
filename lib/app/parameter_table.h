// The one table of the parameters a user sets by name (docs/cli.md,
// "Parameters"): each row gives its scene-file key, command-line option,
// type, range, help, the value --paper gives it and the SceneSettings field
// it sets. The scene-file reader and writer, the command line, --help,
// --paper and the docs' table all come from it: a new parameter is one row.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/scene_settings.h"
#include "core/parsed.h"
#include "io/json_value.h"

namespace ib {

// Where a parameter stands in a scene file: at the top, or in its
// "strategy", "parameters" or "output" object.
enum class ParameterSection { Top, Strategy, Parameters, Output };

enum class ParameterKind {
    Number,       // finite, in [min, max]
    Integer,      // whole, in [min, max]
    Choice,       // one of `choices` (its value is the choice's number)
    Flag,         // true or false (1 or 0)
    NumberOrOff,  // a number in [min, max], or "off" (infinity)
};

struct Parameter {
    ParameterSection section = ParameterSection::Parameters;
    const char* key = "";   // in its section of a scene file
    const char* flag = "";  // command-line option ("--cell"), or "" for none
    ParameterKind kind = ParameterKind::Number;
    double min = 0, max = 0;                          // Number, Integer, NumberOrOff
    std::vector<std::pair<const char*, int>> choices; // Choice: names (as listed) and values
    const char* help = "";
    // The default's text where it is not a plain value (resample_step's is
    // "σ/4"); nullptr: the default settings' value. A value outside
    // [min, max] then means "automatic" and is not written.
    const char* automatic = nullptr;
    // Where the docs say why (docs/cli.md's table only), or nullptr.
    const char* why = nullptr;
    std::optional<double> paper;  // what --paper sets (the paper's literal method)
    // Only the paper's value goes with batched selection (Algorithm 2 has its
    // own rule): another is a contradiction, not a choice.
    bool exact_selection_only = false;
    double (*get)(const SceneSettings&) = nullptr;
    void (*set)(SceneSettings&, double) = nullptr;

    // What values it takes: "1 to 4096", "share, paper", "flag".
    std::string values() const;
    // The value as a user writes it: "32", "0.25", "off", "share", "true".
    std::string text(double value) const;
    // Reads a command-line value; the error says what is wrong with `text`.
    Parsed<double> parse(const std::string& text) const;
    // Reads a scene file's value (an Input error at its JSON pointer).
    double read(const JsonValue& value) const;
    // The value as a scene file holds it.
    nlohmann::ordered_json json(double value) const;
    // Whether `value` is the automatic one (not written).
    bool is_automatic(double value) const;
};

// Every row, in the order a scene file writes them.
const std::vector<Parameter>& parameter_table();

// The row of a command-line option ("--cell"), or nullptr.
const Parameter* parameter_by_flag(const std::string& flag);

// --paper: every row's paper value.
void apply_paper_values(SceneSettings& settings);

// The values a scene file or command line gave, by row, in table order.
using GivenParameters = std::vector<std::pair<const Parameter*, double>>;

// Sets the given values, then checks them together: a row that goes with
// exact selection only, given another value than the paper's under batched
// selection, is refused. Returns that row, or nullptr when all are set.
const Parameter* apply_parameters(SceneSettings& settings, const GivenParameters& given);

// Reads the rows of `section` present in a scene file's object `object`
// (its other keys are the caller's) into `settings`.
void read_parameter_section(JsonObject& object, ParameterSection section, SceneSettings& settings);

// A section's rows as a scene file writes them: automatic values, and under
// batched selection the rows of exact selection only, are left out.
nlohmann::ordered_json parameter_section_json(const SceneSettings& settings, ParameterSection section);

// A command-line option's help: the row's help, its default and its paper value.
std::string parameter_help(const Parameter& p);

// "--coverage paper --budget paper ...": what --paper stands for.
std::string paper_options_text();

// The docs' parameter table (docs/cli.md, "Parameters"), in Markdown.
std::string parameter_table_markdown();

}  // namespace ib
