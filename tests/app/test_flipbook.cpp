#include <catch2/catch.hpp>

#include "app/flipbook.h"

using namespace ib;

TEST_CASE("the flipbook page holds every frame, its verdicts and plots, as data a title cannot break out of",
          "[app][flipbook]") {
    Flipbook book;
    book.title = "walk <take 2> </script><b>bold</b>";
    book.summary = "1 of 2 frames differ";
    book.frames = {{0, true, "<svg id=\"f0\"/>", "", "identical", "", "", ""},
                   {1, false, "<svg id=\"f1\"/>", "<svg id=\"a1\"/>", "differs", "stroke 3 moved 2.5 px",
                    "ghosting=14 px;lattice_fold=4 quads", "data:image/png;base64,AAAA"}};
    book.plots = {{"E_d", {{1, 0.004}}, {}, std::nullopt, 0.05}};
    const std::string html = flipbook_html(book);
    CHECK(html == flipbook_html(book));
    CHECK(html.rfind("<!DOCTYPE html>", 0) == 0);
    // Text goes in as JSON strings (shown with textContent), "</" escaped so
    // that no string ends the script.
    CHECK(html.find("\"title\":\"walk <take 2> <\\/script><b>bold<\\/b>\"") != std::string::npos);
    CHECK(html.find("</script><b>") == std::string::npos);
    CHECK(html.find("1 of 2 frames differ") != std::string::npos);
    CHECK(html.find("stroke 3 moved 2.5 px") != std::string::npos);
    CHECK(html.find("differs") != std::string::npos);
    CHECK(html.find("E_d") != std::string::npos);
    // The review's reasons travel with their frame; the page marks and lists it.
    CHECK(html.find("\"review\":\"ghosting=14 px;lattice_fold=4 quads\"") != std::string::npos);
    CHECK(html.find("\"review\":\"\"") != std::string::npos);
    CHECK(html.find("id=\"review\"") != std::string::npos);
    // A PNG difference's heat map travels with its frame.
    CHECK(html.find("\"heat\":\"data:image/png;base64,AAAA\"") != std::string::npos);
}
