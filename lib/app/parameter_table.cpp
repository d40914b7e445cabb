#include "app/parameter_table.h"

#include <cmath>
#include <limits>
#include <type_traits>

#include "core/number_format.h"
#include "core/text.h"

namespace ib {

namespace {

using Getter = double (*)(const SceneSettings&);
using Setter = void (*)(SceneSettings&, double);
using Section = ParameterSection;
using Kind = ParameterKind;

template <class T>
double to_value(T v) {
    if constexpr (std::is_enum_v<T>) return double(int(v));
    else return double(v);
}

template <class T>
T from_value(double v) {
    if constexpr (std::is_enum_v<T>) return T(int(v));
    else if constexpr (std::is_same_v<T, bool>) return v != 0;
    else return T(v);
}

// The getter and setter of one SceneSettings field, of any type.
struct Field {
    Getter get;
    Setter set;
};
#define IB_FIELD(expr)                                                  \
    Field {                                                             \
        [](const SceneSettings& s) { return to_value(s.expr); },        \
            [](SceneSettings& s, double v) { s.expr = from_value<std::decay_t<decltype(s.expr)>>(v); } \
    }

// What values a row takes.
struct Values {
    Kind kind = Kind::Number;
    double min = 0, max = 0;
    std::vector<std::pair<const char*, int>> choices;
};
Values number(double lo, double hi) { return {Kind::Number, lo, hi, {}}; }
Values whole(double lo, double hi) { return {Kind::Integer, lo, hi, {}}; }
Values number_or_off(double lo, double hi) { return {Kind::NumberOrOff, lo, hi, {}}; }
Values flag() { return {Kind::Flag, 0, 1, {}}; }
Values one_of(std::vector<std::pair<const char*, int>> choices) { return {Kind::Choice, 0, 0, std::move(choices)}; }

Parameter row(Section section, const char* key, const char* flag, Values values, const char* help, Field field) {
    Parameter p;
    p.section = section;
    p.key = key;
    p.flag = flag;
    p.kind = values.kind;
    p.min = values.min;
    p.max = values.max;
    p.choices = std::move(values.choices);
    p.help = help;
    p.get = field.get;
    p.set = field.set;
    return p;
}

Parameter paper(Parameter p, double value) {
    p.paper = value;
    return p;
}

Parameter why(Parameter p, const char* where) {
    p.why = where;
    return p;
}

constexpr double kOff = std::numeric_limits<double>::infinity();

std::vector<Parameter> make_table() {
    using B = LengthBudget;
    using C = CoverageCriterion;
    Parameter stamp = paper(row(Section::Parameters, "resample_step", "--stamp-step", number(0.1, 100),
                                "Arc-length step of the density stamps, px", IB_FIELD(params.density.resample_step)),
                            PaperRules::resample_step);
    stamp.automatic = "σ/4, 6 px at ℓ = 32";
    stamp.why = "[performance.md](performance.md), \"Stamp spacing\"";
    Parameter coverage = paper(
        row(Section::Parameters, "coverage", "--coverage", one_of({{"share", int(C::Share)}, {"paper", int(C::Paper)}}),
            "Algorithm 1's criterion: share (C/C0, one candidate per key stroke and frame) or paper (C)",
            IB_FIELD(params.rule.criterion)),
        int(C::Paper));
    coverage.exact_selection_only = true;
    coverage.why = "[method.md](method.md), \"Selection rule\"";
    Parameter budget = paper(
        row(Section::Parameters, "budget", "--budget",
            one_of({{"ink", int(B::Ink)}, {"balanced", int(B::Balanced)}, {"paper", int(B::Paper)}}),
            "Length budget: ink (balanced, then the frame's rendered ink matched to its keys'), balanced (each "
            "pick brings L closer to L*) or paper (stop at L >= L*)",
            IB_FIELD(params.rule.budget)),
        int(B::Paper));
    budget.exact_selection_only = true;
    budget.why = "[method.md](method.md), \"The ink budget\"";
    return {
        row(Section::Top, "seed", "--seed", whole(0, double(1LL << 53)), "Random seed", IB_FIELD(seed)),
        row(Section::Strategy, "delta_d", "--delta-d", whole(0, 10000),
            "Δd: frames a disappearing stroke stays away", IB_FIELD(params.strategy.delta_d)),
        row(Section::Strategy, "delta_a", "--delta-a", whole(0, 10000), "Δa: frames an appearing stroke is kept",
            IB_FIELD(params.strategy.delta_a)),
        row(Section::Strategy, "beta", "--beta", number(0, 1), "β: perturbation of kept strokes",
            IB_FIELD(params.strategy.beta)),
        row(Section::Strategy, "sync", "--sync", flag(), "Synchronized initial lifetimes (the paper's sync variant)",
            IB_FIELD(params.strategy.sync)),
        row(Section::Parameters, "lattice_cell", "--cell", number(1, 4096),
            "Lattice cell size ℓ in px; the density kernel σ = ¾ℓ", IB_FIELD(params.density.lattice_cell)),
        stamp,
        row(Section::Parameters, "candidates_per_stroke", "--candidates", whole(0, 10000),
            "Linear perturbations N per key stroke", IB_FIELD(params.candidates.per_stroke)),
        row(Section::Parameters, "perturbation", "", number(0, 1), "Range of L's entries in Eq. 1",
            IB_FIELD(params.candidates.linear_range)),
        row(Section::Parameters, "slide_fraction", "", number(0, 1),
            "Sliding reach, a fraction of the stroke's length (Eq. 2)", IB_FIELD(params.candidates.slide_fraction)),
        row(Section::Parameters, "min_coverage", "", number(0, 1),
            "Share of a candidate's points that must lie on its key stroke's density",
            IB_FIELD(params.candidates.min_coverage)),
        paper(row(Section::Parameters, "filter_level", "--filter-level", number(0, 0.99),
                  "Candidate filter: a point counts as on its key stroke where D_S > level × max D_S",
                  IB_FIELD(params.candidates.filter_level)),
              PaperRules::filter_level),
        why(paper(row(Section::Parameters, "ink_offset", "--ink-offset", number_or_off(0, 1000),
                      "Ink filter: keep a perturbed candidate only when its mean distance to its key's ink is at "
                      "most this many px (off: the paper's candidates); also bounds β's jitter. Not applied with "
                      "batched selection",
                      IB_FIELD(params.candidates.max_ink_offset)),
                  kOff),
            "[method.md](method.md), \"Tight inbetweens\""),
        coverage,
        budget,
        paper(row(Section::Parameters, "key_fade", "--key-fade", number(0, 1),
                  "Time over which candidates fade in from their key stroke", IB_FIELD(params.key_fade)),
              PaperRules::key_fade),
        row(Section::Parameters, "consensus", "--consensus", number(0, 1000),
            "Rank key strokes that lie on the other key's ink first, by 1/(1+(d/PX)^2), at least 0.9 (0: off; 4 is "
            "what docs/method.md measured)",
            IB_FIELD(params.rule.consensus)),
        row(Section::Parameters, "max_segment", "", number(0.1, 1000),
            "Key strokes are subdivided so that no segment is longer, px", IB_FIELD(max_segment)),
        row(Section::Parameters, "selection", "--selection",
            one_of({{"exact", int(Selection::Exact)}, {"batched", int(Selection::Batched)}}),
            "Algorithm 1 (exact) or its batched variant, Algorithm 2 (batched)", IB_FIELD(params.selection)),
        row(Section::Parameters, "batch_gamma", "", number(0, 1), "γ of Algorithm 2", IB_FIELD(params.batch.gamma)),
        row(Section::Parameters, "batch_omega", "", number(1e-3, 1), "ω of Algorithm 2", IB_FIELD(params.batch.omega)),
        row(Section::Output, "scale", "--scale", number(0.01, 16), "PNG (and GIF, sheet) size: canvas × SCALE",
            IB_FIELD(output.scale)),
        row(Section::Output, "background", "--background", one_of({{"white", 0}, {"transparent", 1}}), "PNG background",
            IB_FIELD(output.transparent)),
    };
}

#undef IB_FIELD

// The choices' names: `"a", "b" or "c"`, `a,b,c`, ...
std::string alternatives(const Parameter& p, bool quote, const char* separator, const char* last_separator) {
    std::string s;
    for (size_t i = 0; i < p.choices.size(); ++i) {
        if (i) s += i + 1 == p.choices.size() ? last_separator : separator;
        s += quote ? "\"" + std::string(p.choices[i].first) + "\"" : p.choices[i].first;
    }
    return s;
}

const char* section_prefix(Section s) {
    switch (s) {
        case Section::Strategy: return "strategy.";
        case Section::Parameters: return "parameters.";
        case Section::Output: return "output.";
        case Section::Top: break;
    }
    return "";
}

// The number of choice `name`, or nullopt.
std::optional<double> choice_value(const Parameter& p, const std::string& name) {
    for (const auto& [choice, v] : p.choices)
        if (name == choice) return double(v);
    return std::nullopt;
}

std::string default_text(const Parameter& p) {
    return p.automatic ? std::string(p.automatic) : p.text(p.get(SceneSettings{}));
}

}  // namespace

std::string Parameter::values() const {
    const Parameter& p = *this;
    switch (p.kind) {
        case Kind::Choice: return alternatives(p, false, ", ", ", ");
        case Kind::Flag: return "flag";
        case Kind::NumberOrOff: return format_shortest(p.min) + " to " + format_shortest(p.max) + ", or off";
        case Kind::Integer: return "whole, " + format_shortest(p.min) + " to " + format_shortest(p.max);
        case Kind::Number: break;
    }
    return format_shortest(p.min) + " to " + format_shortest(p.max);
}

std::string Parameter::text(double value) const {
    switch (kind) {
        case Kind::Choice:
            for (const auto& [name, v] : choices)
                if (v == int(value)) return name;
            return "?";
        case Kind::Flag: return value != 0 ? "true" : "false";
        case Kind::NumberOrOff:
            if (std::isinf(value)) return "off";
            break;
        case Kind::Number:
        case Kind::Integer: break;
    }
    return format_shortest(value);
}

Parsed<double> Parameter::parse(const std::string& text) const {
    if (kind == Kind::Choice) {
        if (const std::optional<double> v = choice_value(*this, text)) return *v;
        return ParseError{0, text + " not in {" + alternatives(*this, false, ",", ",") + "}"};
    }
    if (kind == Kind::Flag) {
        if (text == "true") return 1.0;
        if (text == "false") return 0.0;
        return ParseError{0, "expected true or false: " + text};
    }
    if (kind == Kind::NumberOrOff && text == "off") return kOff;
    const std::optional<double> number = parse_number(text);
    if (!number) return ParseError{0, "expected a number: " + text};
    const double v = *number;
    if (!std::isfinite(v)) return ParseError{0, "not a finite number: " + text};
    if (kind == Kind::Integer && v != std::floor(v)) return ParseError{0, "expected a whole number: " + text};
    if (v < min || v > max)
        return ParseError{0, text + " not in range " + format_shortest(min) + " to " + format_shortest(max)};
    return v;
}

double Parameter::read(const JsonValue& value) const {
    switch (kind) {
        case Kind::Choice:
            if (value.is_string())
                if (const std::optional<double> v = choice_value(*this, value.string())) return *v;
            value.fail("expected " + alternatives(*this, true, ", ", " or "));
        case Kind::Flag: return value.boolean() ? 1 : 0;
        case Kind::NumberOrOff:
            if (value.is_string()) {
                if (value.string() != "off") value.fail("expected a distance in px or \"off\"");
                return kOff;
            }
            return value.number_in(min, max);
        case Kind::Integer: return double(value.integer_in(long(min), long(max)));
        case Kind::Number: break;
    }
    return value.number_in(min, max);
}

nlohmann::ordered_json Parameter::json(double value) const {
    switch (kind) {
        case Kind::Choice: return text(value);
        case Kind::Flag: return value != 0;
        case Kind::Integer: return static_cast<long long>(value);
        case Kind::NumberOrOff:
            if (std::isinf(value)) return "off";
            break;
        case Kind::Number: break;
    }
    return value;
}

bool Parameter::is_automatic(double value) const {
    return automatic && (value < min || value > max);
}

const std::vector<Parameter>& parameter_table() {
    static const std::vector<Parameter> table = make_table();
    return table;
}

const Parameter* parameter_by_flag(const std::string& flag) {
    for (const Parameter& p : parameter_table())
        if (flag == p.flag) return &p;
    return nullptr;
}

void apply_paper_values(SceneSettings& settings) {
    for (const Parameter& p : parameter_table())
        if (p.paper) p.set(settings, *p.paper);
}

const Parameter* apply_parameters(SceneSettings& settings, const GivenParameters& given) {
    for (const auto& [p, value] : given) p->set(settings, value);
    if (settings.params.selection != Selection::Batched) return nullptr;
    for (const auto& [p, value] : given)
        if (p->exact_selection_only && value != *p->paper) return p;
    return nullptr;
}

void read_parameter_section(JsonObject& object, ParameterSection section, SceneSettings& settings) {
    GivenParameters given;
    for (const Parameter& p : parameter_table())
        if (p.section == section && object.has(p.key)) given.emplace_back(&p, p.read(object.get(p.key)));
    if (const Parameter* refused = apply_parameters(settings, given)) object.get(refused->key).fail(kBatchedRuleOnly);
}

nlohmann::ordered_json parameter_section_json(const SceneSettings& settings, ParameterSection section) {
    nlohmann::ordered_json o = nlohmann::ordered_json::object();
    const bool batched = settings.params.selection == Selection::Batched;
    for (const Parameter& p : parameter_table()) {
        // Under batched selection the rows of exact selection do not apply
        // (and a value other than the paper's would be refused).
        if (p.section != section || (batched && p.exact_selection_only)) continue;
        const double value = p.get(settings);
        if (!p.is_automatic(value)) o[p.key] = p.json(value);
    }
    return o;
}

std::string parameter_help(const Parameter& p) {
    std::string help = std::string(p.help) + " (default " + default_text(p);
    if (p.paper) help += "; --paper: " + p.text(*p.paper);
    return help + ")";
}

std::string paper_options_text() {
    std::string s;
    for (const Parameter& p : parameter_table())
        if (p.paper) s += (s.empty() ? "" : " ") + std::string(p.flag) + " " + p.text(*p.paper);
    return s;
}

std::string parameter_table_markdown() {
    std::string md = "| scene file | option | values | default | `--paper` | meaning |\n|---|---|---|---|---|---|\n";
    for (const Parameter& p : parameter_table()) {
        md += "| `" + std::string(section_prefix(p.section)) + p.key + "` | " +
              (*p.flag ? "`" + std::string(p.flag) + "`" : std::string("—")) + " | " + p.values() + " | " +
              default_text(p) + " | " + (p.paper ? p.text(*p.paper) : std::string()) + " | " + p.help;
        if (p.exact_selection_only) md += "; exact selection only: with batched selection anything but `paper` is refused";
        if (p.why) md += ". Why: " + std::string(p.why);
        md += " |\n";
    }
    return md;
}

}  // namespace ib
