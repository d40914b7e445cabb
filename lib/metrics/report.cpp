#include "metrics/report.h"

#include <algorithm>
#include <cmath>

#include "core/number_format.h"

namespace ib {

static std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string o = "\"";
    for (char c : s) {
        if (c == '"') o += '"';
        o += c;
    }
    return o + "\"";
}

std::string metrics_csv(const std::vector<MetricsRow>& rows, bool timings) {
    std::string o =
        "frame,layer,layer_name,kind,interval,t,strokes,length,L_star,E_f,E_p,E_s,E_m,E_d,key_coverage,median_length,"
        "key_median_length,ink_ratio,ink_distance,looseness,registration_mean,registration_p95,part_coverage_min,review,"
        "review_reasons";
    o += timings ? ",synthesis_ms\n" : "\n";
    auto num = [](double v) { return format_fixed(v, 6); };
    for (const MetricsRow& r : rows) {
        o += std::to_string(r.frame) + "," + std::to_string(r.layer) + "," + csv_field(r.layer_name) + "," +
             (r.key ? "key," : "inbetween,") + std::to_string(r.interval) + "," + num(r.t) + "," + std::to_string(r.strokes) + "," + num(r.length) + "," +
             num(r.L_star) + "," + num(r.E_f) + "," + num(r.E_p) + ",";
        // A key row measures the pop into the key: E_s, E_m, E_d and the
        // coverage are left empty (nothing was synthesized there).
        if (!r.key) o += num(r.E_s) + "," + num(r.E_m) + "," + num(r.E_d) + "," + num(r.key_coverage);
        else o += ",,,";
        o += "," + num(r.median_length) + "," + num(r.key_median_length);
        o += r.has_ink ? "," + num(r.ink_ratio) + "," + num(r.ink_distance) + "," + num(r.looseness) : ",,,";
        o += r.has_registration ? "," + num(r.registration_mean) + "," + num(r.registration_p95) : ",,";
        // Appended after the earlier columns, so that scripts reading them by
        // position keep reading the same values.
        o += r.key ? "," : "," + num(r.part_coverage_min);
        o += r.key ? ",0," : std::string(r.review ? ",1," : ",0,") + csv_field(r.review_reasons);
        if (timings) o += "," + format_fixed(r.synthesis_ms, 3);
        o += "\n";
    }
    return o;
}

Summary summarize(std::vector<double> v) {
    Summary s;
    s.count = v.size();
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    for (double x : v) s.mean += x;
    s.mean /= double(v.size());
    const size_t n = v.size();
    s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    s.p95 = v[std::min(n - 1, size_t(std::ceil(0.95 * double(n))) - 1)];
    s.max = v.back();
    return s;
}

}  // namespace ib
