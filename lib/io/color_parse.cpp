#include "io/color_parse.h"

#include <cstdio>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <string>

#include "core/text.h"

namespace ib {

static int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    c = char(std::tolower(static_cast<unsigned char>(c)));
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    return -1;
}

Parsed<Color> parse_color(std::string_view s) {
    const Parsed<Color> not_a_colour(
        ParseError{0, "expected #rrggbb, #rrggbbaa, #rgb, rgb(r, g, b) or a colour name"});
    s = trim_blanks(s);
    if (s.empty()) return not_a_colour;
    if (s[0] == '#') {
        s.remove_prefix(1);
        for (char c : s)
            if (hex_digit(c) < 0) return not_a_colour;
        Color c;
        if (s.size() == 3) {
            c.r = uint8_t(hex_digit(s[0]) * 17);
            c.g = uint8_t(hex_digit(s[1]) * 17);
            c.b = uint8_t(hex_digit(s[2]) * 17);
            return c;
        }
        if (s.size() == 6 || s.size() == 8) {
            auto byte = [&](size_t i) { return uint8_t(hex_digit(s[i]) * 16 + hex_digit(s[i + 1])); };
            c.r = byte(0);
            c.g = byte(2);
            c.b = byte(4);
            if (s.size() == 8) c.a = byte(6);
            return c;
        }
        return not_a_colour;
    }
    if (s.substr(0, 4) == "rgb(" && s.back() == ')') {
        std::string_view body = s.substr(4, s.size() - 5);
        int channel[3];
        for (int k = 0; k < 3; ++k) {
            body = trim_blanks(body);
            double v = 0;
            auto r = std::from_chars(body.data(), body.data() + body.size(), v);
            if (r.ec != std::errc()) return not_a_colour;
            body.remove_prefix(size_t(r.ptr - body.data()));
            if (!body.empty() && body[0] == '%') {
                v = v * 255.0 / 100.0;
                body.remove_prefix(1);
            }
            channel[k] = int(std::clamp(v + 0.5, 0.0, 255.0));
            body = trim_blanks(body);
            if (k < 2) {
                if (body.empty() || body[0] != ',') return not_a_colour;
                body.remove_prefix(1);
            }
        }
        if (!trim_blanks(body).empty()) return not_a_colour;
        return Color{uint8_t(channel[0]), uint8_t(channel[1]), uint8_t(channel[2]), 255};
    }
    struct Named {
        const char* name;
        Color c;
    };
    static const Named kNamed[] = {
        {"black", {0, 0, 0, 255}},       {"white", {255, 255, 255, 255}}, {"red", {255, 0, 0, 255}},
        {"green", {0, 128, 0, 255}},     {"blue", {0, 0, 255, 255}},      {"gray", {128, 128, 128, 255}},
        {"grey", {128, 128, 128, 255}},  {"yellow", {255, 255, 0, 255}},  {"lime", {0, 255, 0, 255}},
        {"cyan", {0, 255, 255, 255}},    {"magenta", {255, 0, 255, 255}}, {"orange", {255, 165, 0, 255}},
        {"purple", {128, 0, 128, 255}},  {"navy", {0, 0, 128, 255}},      {"maroon", {128, 0, 0, 255}},
        {"silver", {192, 192, 192, 255}}, {"teal", {0, 128, 128, 255}},   {"olive", {128, 128, 0, 255}},
    };
    std::string lower(s);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    for (const Named& n : kNamed)
        if (lower == n.name) return n.c;
    return not_a_colour;
}

std::string format_color(const Color& c) {
    char buf[16];
    if (c.a == 255) std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
    else std::snprintf(buf, sizeof buf, "#%02x%02x%02x%02x", c.r, c.g, c.b, c.a);
    return buf;
}

}  // namespace ib
