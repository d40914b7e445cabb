// The Frite reader on inline documents (the real ones, in ../shared, are
// exercised by tests/app/test_frite.cpp).
#include <catch2/catch.hpp>

#include "core/error.h"
#include "io/frite_reader.h"
#include "support.h"

using namespace ib;

namespace {

const char* kDocument = R"(<!DOCTYPE FriteDocument>
<document><editor width="200" height="100"><layer name="arm" id="1">
<vectorkeyframe frame="3"><strokes size="2">
<stroke id="0" size="3" thickness="2.5" color="80102030">-10 -20 0 0.5 0 0 0 1 10 20 0 0.25</stroke>
<stroke id="1" size="2" invisible="1">0 0 0 1 5 5 0 1</stroke>
</strokes></vectorkeyframe>
<vectorkeyframe frame="9"><strokes size="1"><stroke id="4" size="2">1 2 0 1 3 4 0 1</stroke></strokes></vectorkeyframe>
</layer></editor></document>)";

std::string error_of(const std::string& text) {
    Warnings w;
    return test::input_error_of([&] { parse_frite(text, "doc.xml", w); });
}

}  // namespace

TEST_CASE("Frite: keys, strokes centred on the canvas, thickness, ARGB colour, pressure", "[io][frite]") {
    Warnings w;
    const FriteDocument d = parse_frite(kDocument, "doc.xml", w);
    CHECK(d.width == 200);
    CHECK(d.height == 100);
    REQUIRE(d.layers.size() == 1);
    CHECK(d.layers[0].name == "arm");
    REQUIRE(d.layers[0].keys.size() == 2);
    const FriteKey& k = d.layers[0].keys[0];
    CHECK(k.frame == 3);
    CHECK(d.layers[0].keys[1].frame == 9);
    REQUIRE(k.strokes.size() == 1);  // the invisible stroke is left out
    const Stroke& s = k.strokes[0];
    CHECK(s.id == 0);
    CHECK(s.thickness == 2.5);
    CHECK(s.color == Color{0x10, 0x20, 0x30, 0x80});
    REQUIRE(s.points.size() == 3);
    CHECK(s.points[0] == Vec2(90, 30));  // coordinates from the canvas centre (100, 50)
    CHECK(s.points[2] == Vec2(110, 70));
    CHECK(s.pressure == std::vector<double>{0.5, 1, 0.25});
    CHECK(d.layers[0].keys[1].strokes[0].color == Color{0, 0, 0, 255});  // no colour: black
    bool invisible_noted = false;
    for (const std::string& m : w.list()) invisible_noted = invisible_noted || m.find("invisible") != std::string::npos;
    CHECK(invisible_noted);
}

TEST_CASE("Frite: malformed documents name the file and line", "[io][frite]") {
    const std::string doc = kDocument;
    auto with = [&](const std::string& from, const std::string& to) {
        std::string d = doc;
        d.replace(d.find(from), from.size(), to);
        return d;
    };
    CHECK_THAT(error_of(with("size=\"3\"", "size=\"4\"")), Catch::StartsWith("doc.xml:4") && Catch::Contains("numbers for size"));
    CHECK_THAT(error_of(with("<document>", "<documents>")), Catch::Contains("doc.xml:") );
    CHECK_THAT(error_of(with("width=\"200\"", "width=\"-1\"")), Catch::Contains("must be positive"));
    CHECK_THAT(error_of(with("thickness=\"2.5\"", "thickness=\"nan\"")), Catch::Contains("thickness"));
    CHECK_THAT(error_of(doc.substr(0, 120)), Catch::StartsWith("doc.xml:"));
}


TEST_CASE("Frite: <strokevisibility> gives each point its threshold", "[io][frite][visibility]") {
    Warnings w;
    // One entry names a point the stroke does not have, one a stroke that is gone (Frite keeps both).
    const FriteDocument d =
        parse_frite(test::frite_visibility_document(std::to_string(test::frite_point_key(1, 40)) + " 0.3 " + std::to_string(test::frite_point_key(9, 0)) + " 0.3"),
                    "doc.xml", w);
    const std::vector<Stroke>& s = d.layers[0].keys[0].strokes;
    REQUIRE(s.size() == 3);
    CHECK(s[0].visibility.empty());
    REQUIRE(s[1].visibility.size() == 10);
    REQUIRE(s[2].visibility.size() == 10);
    for (int i = 0; i < 10; ++i) {
        CHECK(s[1].visibility[size_t(i)] == 0.5);
        CHECK(s[2].visibility[size_t(i)] == -0.5);
    }
    CHECK(d.layers[0].keys[1].strokes[0].visibility.empty());
    bool noted = false;
    for (const std::string& n : w.notes()) noted = noted || n.find("2 visibility thresholds name points") != std::string::npos;
    CHECK(noted);
    for (const std::string& n : w.notes()) CHECK(n.find("ignoring <strokevisibility>") == std::string::npos);
}

TEST_CASE("Frite: bad visibility thresholds name the line", "[io][frite][visibility]") {
    const std::string nan_case = error_of(test::frite_visibility_document(std::to_string(test::frite_point_key(1, 0)) + " nan"));
    CHECK(nan_case.find("doc.xml:2") == 0);
    CHECK(nan_case.find("not a number") != std::string::npos);
    const std::string high = error_of(test::frite_visibility_document(std::to_string(test::frite_point_key(1, 0)) + " 1.5"));
    CHECK(high.find("threshold 1.5 of stroke 1 point 0 is outside [-2, 1]") != std::string::npos);
    CHECK(error_of(test::frite_visibility_document(std::to_string(test::frite_point_key(1, 0)) + " -3")).find("outside [-2, 1]") !=
          std::string::npos);
    CHECK(error_of(test::frite_visibility_document("7")).find("pairs") != std::string::npos);
    CHECK(error_of(test::frite_visibility_document("2.5 0.1")).find("not an integer") != std::string::npos);
}

TEST_CASE("Frite: a rigid transform that moves the key is named, not applied", "[io][frite]") {
    auto with_translation = [](const std::string& x) {
        std::string doc = test::frite_visibility_document();
        const std::string rigid = "<rigidTransform><translation><X><interp_points size=\"2\">0 0 1 " + x +
                                  "</interp_points></X></translation></rigidTransform></vectorkeyframe>";
        return doc.replace(doc.find("</vectorkeyframe>"), 17, rigid);
    };
    Warnings still, moved;
    parse_frite(with_translation("0"), "doc.xml", still);
    parse_frite(with_translation("25"), "doc.xml", moved);
    auto mentions = [](const Warnings& w) {
        for (const std::string& s : w.list())
            if (s.find("keyframe 0 has a rigid transform") != std::string::npos) return true;
        return false;
    };
    CHECK_FALSE(mentions(still));
    CHECK(mentions(moved));
}
