#include <catch2/catch.hpp>

#include "app/parameter_table.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/scene.h"
#include "app/scene_file.h"
#include "app/scene_writer.h"
#include "core/error.h"
#include "support.h"

using namespace ib;

namespace {

// A value of row `p` other than its default, in range.
double other_value(const Parameter& p) {
    const double d = p.get(SceneSettings{});
    switch (p.kind) {
        case ParameterKind::Choice:
            for (const auto& [name, v] : p.choices)
                if (v != int(d)) return v;
            break;
        case ParameterKind::Flag: return d != 0 ? 0 : 1;
        case ParameterKind::NumberOrOff: return std::isinf(d) ? p.min : std::numeric_limits<double>::infinity();
        case ParameterKind::Number:
        case ParameterKind::Integer: break;
    }
    return d == p.min || p.is_automatic(d) ? p.max : p.min;
}

// A scene file of two sample keys with these settings, as the writer writes them.
std::string scene_text(const SceneSettings& s) {
    nlohmann::ordered_json j = {
        {"format", "inbetween-scene"},
        {"version", 1},
        {"keys", {{{"drawing", test::source_path("samples/01_style/key1.json")}, {"frame", 0}},
                  {{"drawing", test::source_path("samples/01_style/key2.json")}, {"frame", 3}}}}};
    j.update(parameter_section_json(s, ParameterSection::Top));
    j["strategy"] = parameter_section_json(s, ParameterSection::Strategy);
    j["parameters"] = parameter_section_json(s, ParameterSection::Parameters);
    j["output"] = parameter_section_json(s, ParameterSection::Output);
    return j.dump();
}

Scene read_scene(const std::string& text) {
    Warnings w;
    return parse_scene(text, test::source_path("tests/scene.json"), w, KeyReading{key_without_strokes, std::nullopt});
}

const char* section_name(ParameterSection s) {
    switch (s) {
        case ParameterSection::Strategy: return "strategy";
        case ParameterSection::Parameters: return "parameters";
        case ParameterSection::Output: return "output";
        case ParameterSection::Top: break;
    }
    return "";
}

std::string read_file(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

}  // namespace

TEST_CASE("every parameter's value goes through the scene writer and reader, and changes that row only",
          "[app][parameters]") {
    for (const Parameter& p : parameter_table()) {
        INFO(p.key);
        SceneSettings settings;
        const double v = other_value(p);
        p.set(settings, v);
        const Scene scene = read_scene(scene_text(settings));
        CHECK(p.get(scene) == v);
        for (const Parameter& q : parameter_table())
            if (&q != &p) CHECK(q.get(scene) == q.get(SceneSettings{}));
    }
}

TEST_CASE("a scene file's value out of a row's range is refused at its JSON pointer", "[app][parameters]") {
    for (const Parameter& p : parameter_table()) {
        if (p.kind == ParameterKind::Flag) continue;
        INFO(p.key);
        nlohmann::json bad = p.kind == ParameterKind::Choice ? nlohmann::json("nonsense") : nlohmann::json(p.max + 1);
        nlohmann::json scene = nlohmann::json::parse(scene_text(SceneSettings{}));
        const std::string section = section_name(p.section);
        (section.empty() ? scene : scene[section])[p.key] = bad;
        const std::string pointer = (section.empty() ? "" : "/" + section) + "/" + p.key;
        CHECK_THROWS_WITH(read_scene(scene.dump()), Catch::Contains(pointer));
    }
}

TEST_CASE("a command-line value reads back as the text it is written as, and out of range is refused",
          "[app][parameters]") {
    for (const Parameter& p : parameter_table()) {
        INFO(p.key);
        if (!*p.flag || p.kind == ParameterKind::Flag) continue;
        CHECK(parameter_by_flag(p.flag) == &p);
        for (const double v : {p.get(SceneSettings{}), other_value(p)}) {
            if (p.is_automatic(v)) continue;
            const Parsed<double> back = p.parse(p.text(v));
            REQUIRE(back);
            CHECK(*back == v);
        }
        CHECK_FALSE(p.parse("nonsense"));
        if (p.kind != ParameterKind::Choice) {
            CHECK_FALSE(p.parse(p.text(p.max * 2 + 1)));
            CHECK_FALSE(p.parse("nan"));
        }
    }
    CHECK(parameter_by_flag("--cell")->parse("0").error().message == "0 not in range 1 to 4096");
    CHECK(parameter_by_flag("--budget")->parse("heavy").error().message == "heavy not in {ink,balanced,paper}");
    CHECK(parameter_by_flag("--candidates")->parse("1.5").error().message == "expected a whole number: 1.5");
}

TEST_CASE("the values of --paper are the paper's rules of synthesis", "[app][parameters]") {
    SceneSettings from_table;
    apply_paper_values(from_table);
    SceneSettings from_synth;
    use_paper_rules(from_synth.params);
    for (const Parameter& p : parameter_table()) {
        INFO(p.key);
        CHECK(p.get(from_table) == p.get(from_synth));
    }
    CHECK(paper_options_text().find("--ink-offset off") != std::string::npos);
}

TEST_CASE("under batched selection only the paper's rule may be given", "[app][parameters]") {
    SceneSettings s;
    const Parameter* selection = parameter_by_flag("--selection");
    const Parameter* coverage = parameter_by_flag("--coverage");
    const double batched = double(int(Selection::Batched));
    CHECK(apply_parameters(s, {{selection, batched}, {coverage, double(int(CoverageCriterion::Share))}}) == coverage);
    CHECK(apply_parameters(s, {{selection, batched}, {coverage, double(int(CoverageCriterion::Paper))}}) == nullptr);
    CHECK(s.params.rule.criterion == CoverageCriterion::Paper);
}

TEST_CASE("the docs' parameter table and the scene schema are the table's", "[app][parameters]") {
    const std::string docs = read_file(test::source_path("docs/cli.md"));
    const size_t begin = docs.find("-->\n", docs.find("<!-- parameters:begin"));
    const size_t end = docs.find("<!-- parameters:end -->");
    REQUIRE(begin != std::string::npos);
    REQUIRE(end != std::string::npos);
    CHECK(docs.substr(begin + 4, end - begin - 4) == parameter_table_markdown());

    const nlohmann::json schema = nlohmann::json::parse(read_file(test::source_path("docs/schemas/scene.schema.json")));
    for (const Parameter& p : parameter_table()) {
        INFO(p.key);
        const std::string section = section_name(p.section);
        nlohmann::json props = schema["properties"];
        if (!section.empty()) {
            props = props[section];
            if (props.contains("oneOf")) props = props["oneOf"][1];  // strategy: a string or an object
            props = props["properties"];
        }
        REQUIRE(props.contains(p.key));
        const nlohmann::json& row = props[p.key];
        switch (p.kind) {
            case ParameterKind::Choice: {
                std::vector<std::string> names;
                for (const auto& c : p.choices) names.push_back(c.first);
                CHECK(row["enum"].get<std::vector<std::string>>() == names);
                break;
            }
            case ParameterKind::Flag: CHECK(row["type"] == "boolean"); break;
            case ParameterKind::NumberOrOff:
                CHECK(row["oneOf"][0]["minimum"] == p.min);
                CHECK(row["oneOf"][0]["maximum"] == p.max);
                CHECK(row["oneOf"][1]["const"] == "off");
                break;
            case ParameterKind::Integer:
            case ParameterKind::Number:
                CHECK(row["type"] == (p.kind == ParameterKind::Integer ? "integer" : "number"));
                CHECK(row["minimum"] == p.min);
                CHECK(row["maximum"] == p.max);
        }
    }
}
