#include "app/flipbook.h"

#include <cmath>

#include <nlohmann/json.hpp>

namespace ib {

namespace {

// (frame, value) pairs; a value that is not finite as null.
nlohmann::ordered_json series_json(const std::vector<std::pair<long, double>>& points) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (const auto& [frame, value] : points)
        a.push_back({frame, std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json()});
    return a;
}

nlohmann::ordered_json bound_json(const std::optional<double>& v) {
    return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json();
}

// The page's data: frames and plots, as JSON that is safe inside <script>
// ("</" cannot end the element; bytes that are not UTF-8 become U+FFFD).
std::string book_json(const Flipbook& b) {
    nlohmann::ordered_json j{{"title", b.title}, {"summary", b.summary}};
    j["frames"] = nlohmann::ordered_json::array();
    for (const FlipbookFrame& f : b.frames)
        j["frames"].push_back({{"frame", f.frame}, {"key", f.key}, {"svg", f.svg}, {"approved", f.approved_svg},
                               {"verdict", f.verdict}, {"detail", f.detail}, {"review", f.review}, {"heat", f.heat_map}});
    j["plots"] = nlohmann::ordered_json::array();
    for (const FlipbookPlot& p : b.plots)
        j["plots"].push_back({{"name", p.name}, {"low", bound_json(p.low)}, {"high", bound_json(p.high)},
                              {"points", series_json(p.points)}, {"approved", series_json(p.approved)}});
    const std::string text = j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
    std::string out;
    out.reserve(text.size());
    for (size_t i = 0; i < text.size(); ++i) {
        out += text[i];
        if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += '\\';  // "<\/" in a JSON string is "</"
    }
    return out;
}

const char* const kStyle = R"CSS(
body { font: 14px sans-serif; margin: 16px; color: #222; }
h1 { font-size: 18px; margin: 0 0 4px; }
#summary { margin: 0 0 8px; font-family: monospace; }
#controls button { font-size: 14px; min-width: 64px; }
#controls label { margin-left: 12px; }
#views { display: flex; gap: 12px; margin-top: 8px; }
.view { flex: 1; border: 1px solid #bbb; position: relative; background: #fff; max-width: 900px; }
.heat { width: 100%; display: block; }
.view h2 { font-size: 13px; margin: 0; padding: 2px 6px; background: #eee; }
.stack { position: relative; }
.stack > div { position: absolute; left: 0; top: 0; width: 100%; }
.stack > div.base { position: relative; }
.stack svg { width: 100%; height: auto; display: block; }
.onion { display: none; opacity: 0.3; }
body[data-onion="on"] .onion { display: block; }
.onion-prev g, .onion-prev path { stroke: #c03 !important; }
.onion-next g, .onion-next path { stroke: #06c !important; }
.approved-tint g, .approved-tint path { stroke: #d22 !important; }
.new-tint g, .new-tint path { stroke: #22d !important; }
.new-tint { mix-blend-mode: multiply; opacity: 0.8; }
#timeline { display: flex; gap: 2px; margin-top: 8px; flex-wrap: wrap; }
.tick { width: 14px; height: 22px; background: #ddd; cursor: pointer; font-size: 9px; text-align: center; line-height: 22px; }
.tick.key { background: #888; color: #fff; }
.tick.within { background: #fc6; }
.tick.differs, .tick.missing, .tick.extra { background: #e33; color: #fff; }
.tick.current { outline: 2px solid #000; }
.tick.review { box-shadow: inset 0 -6px 0 #e80; }
#review { margin-top: 8px; font-family: monospace; }
#review h2 { font-size: 13px; margin: 0 0 2px; }
#review a { display: inline-block; margin-right: 12px; color: #a40; cursor: pointer; text-decoration: underline; }
#review-detail { color: #a40; font-family: monospace; min-height: 1.2em; }
#label { margin-left: 12px; font-family: monospace; }
#detail { color: #b00; font-family: monospace; min-height: 1.2em; }
#plots svg { border: 1px solid #ccc; margin: 8px 8px 0 0; background: #fff; }
)CSS";

const char* const kScript = R"JS(
(function () {
  const book = JSON.parse(document.getElementById("book").textContent);
  const frames = book.frames;
  const checking = frames.some(f => f.verdict !== "");
  let index = 0, timer = null;
  const $ = id => document.getElementById(id);
  const clean = svg => svg.replace(/^<\?xml[^>]*>\s*/, "");
  function layer(cls, svg) {
    const d = document.createElement("div");
    d.className = cls;
    d.innerHTML = clean(svg || "");
    return d;
  }
  function view(title, layers) {
    const v = document.createElement("div");
    v.className = "view";
    const h = document.createElement("h2");
    h.textContent = title;
    const s = document.createElement("div");
    s.className = "stack";
    layers.forEach(l => s.appendChild(l));
    v.appendChild(h);
    v.appendChild(s);
    return v;
  }
  function show(i) {
    index = Math.max(0, Math.min(frames.length - 1, i));
    const f = frames[index];
    const prev = frames[index - 1], next = frames[index + 1];
    const onion = () => [layer("onion onion-prev", prev ? (prev.svg || prev.approved) : ""),
                         layer("onion onion-next", next ? (next.svg || next.approved) : "")];
    const views = $("views");
    views.innerHTML = "";
    if (checking) {
      views.appendChild(view("approved", onion().concat([layer("base", f.approved)])));
      views.appendChild(view("new", onion().concat([layer("base", f.svg)])));
      views.appendChild(view("overlay: approved red, new blue",
                             [layer("base approved-tint", f.approved), layer("new-tint", f.svg)]));
      if (f.heat) {
        const img = document.createElement("img");
        img.className = "heat";
        img.src = f.heat;
        views.appendChild(view("PNG difference: orange within the level, red beyond", [img]));
      }
    } else {
      views.appendChild(view("frame", onion().concat([layer("base", f.svg)])));
    }
    document.querySelectorAll(".tick").forEach((t, k) => t.classList.toggle("current", k === index));
    $("slider").value = index;
    $("label").textContent = "frame " + f.frame + (f.key ? " (key)" : "") + "  " + (index + 1) + "/" + frames.length +
                             (f.verdict ? "  " + f.verdict : "");
    $("detail").textContent = f.detail;
    $("review-detail").textContent = f.review ? "needs review: " + f.review.split(";").join(", ") : "";
    document.body.dataset.frame = String(f.frame);
    document.body.dataset.index = String(index);
    drawCursors();
  }
  function play() {
    if (timer) return;
    document.body.dataset.playing = "yes";
    timer = setInterval(() => show((index + 1) % frames.length), 1000 / 12);
  }
  function pause() {
    clearInterval(timer);
    timer = null;
    document.body.dataset.playing = "no";
  }
  function toggleOnion(on) {
    document.body.dataset.onion = on ? "on" : "off";
    $("onion").checked = on;
  }
  function timeline() {
    const t = $("timeline");
    frames.forEach((f, k) => {
      const d = document.createElement("div");
      d.className = "tick" + (f.key ? " key" : "") + (f.verdict && f.verdict !== "identical" ? " " + f.verdict : "") +
                    (f.review ? " review" : "");
      d.title = "frame " + f.frame + (f.key ? " (key)" : "") + (f.detail ? ": " + f.detail : "") +
                (f.review ? (f.detail ? "; " : ": ") + "needs review: " + f.review : "");
      d.textContent = f.key ? "K" : "";
      d.onclick = () => { pause(); show(k); };
      t.appendChild(d);
    });
  }
  // The frames the review flagged, each a link to it.
  function reviewList() {
    const flagged = frames.map((f, k) => [f, k]).filter(([f]) => f.review);
    const r = $("review");
    if (!flagged.length) return;
    const h = document.createElement("h2");
    h.textContent = "needs review: " + flagged.length + " of " + frames.filter(f => !f.key).length + " frames";
    r.appendChild(h);
    flagged.forEach(([f, k]) => {
      const a = document.createElement("a");
      a.className = "review-frame";
      a.dataset.index = String(k);
      a.textContent = "frame " + f.frame + ": " + f.review.split(";").join(", ");
      a.onclick = () => { pause(); show(k); };
      r.appendChild(a);
    });
  }
  // Each metric over the frames; dashed lines at its bounds; the shown frame.
  const cursors = [];
  function plots() {
    const W = 360, H = 140, M = 28;
    book.plots.forEach(p => {
      if (!p.points.length) return;
      const approved = p.approved.filter(q => q[1] !== null);
      const ys = p.points.concat(approved).map(q => q[1]).filter(y => y !== null);
      [p.low, p.high].forEach(b => { if (b !== null) ys.push(b); });
      const x0 = Math.min(...frames.map(f => f.frame)), x1 = Math.max(...frames.map(f => f.frame), x0 + 1);
      let y0 = Math.min(...ys), y1 = Math.max(...ys);
      if (y1 - y0 < 1e-9) { y0 -= 0.5; y1 += 0.5; }
      const X = x => M + (x - x0) / (x1 - x0) * (W - 2 * M), Y = y => H - M + (y0 - y) / (y1 - y0) * (H - 2 * M);
      const ns = "http://www.w3.org/2000/svg";
      const svg = document.createElementNS(ns, "svg");
      svg.setAttribute("width", W);
      svg.setAttribute("height", H);
      svg.setAttribute("class", "plot");
      const add = (tag, attrs) => {
        const e = document.createElementNS(ns, tag);
        Object.entries(attrs).forEach(([k, v]) => e.setAttribute(k, v));
        svg.appendChild(e);
        return e;
      };
      add("text", {x: M, y: 14, "font-size": 12}).textContent = p.name;
      add("text", {x: 2, y: Y(y1) + 4, "font-size": 9}).textContent = y1.toPrecision(3);
      add("text", {x: 2, y: Y(y0) + 4, "font-size": 9}).textContent = y0.toPrecision(3);
      [p.low, p.high].forEach(b => {
        if (b !== null) add("line", {x1: M, x2: W - M, y1: Y(b), y2: Y(b), stroke: "#d22", "stroke-dasharray": "4 3",
                                    class: "bound"});
      });
      if (approved.length) {
        add("polyline", {fill: "none", stroke: "#e39a2d", "stroke-width": 2, class: "approved",
                         points: approved.map(q => X(q[0]) + "," + Y(q[1])).join(" ")});
        add("text", {x: W - M, y: 14, "font-size": 10, "text-anchor": "end", fill: "#e39a2d"}).textContent = "approved";
        add("text", {x: W - M - 56, y: 14, "font-size": 10, "text-anchor": "end", fill: "#225"}).textContent = "this run";
      }
      add("polyline", {fill: "none", stroke: "#225", class: "made",
                       points: p.points.filter(q => q[1] !== null).map(q => X(q[0]) + "," + Y(q[1])).join(" ")});
      const c = add("line", {y1: M / 2, y2: H - M, stroke: "#888"});
      cursors.push({line: c, X: X});
      $("plots").appendChild(svg);
    });
  }
  function drawCursors() {
    cursors.forEach(c => { const x = c.X(frames[index].frame); c.line.setAttribute("x1", x); c.line.setAttribute("x2", x); });
  }
  document.title = book.title;
  $("title").textContent = book.title;
  $("summary").textContent = book.summary;
  $("slider").max = frames.length - 1;
  $("slider").oninput = e => { pause(); show(Number(e.target.value)); };
  $("play").onclick = play;
  $("pause").onclick = pause;
  $("prev").onclick = () => { pause(); show(index - 1); };
  $("next").onclick = () => { pause(); show(index + 1); };
  $("onion").onchange = e => toggleOnion(e.target.checked);
  document.addEventListener("keydown", e => {
    if (e.key === "ArrowRight") { pause(); show(index + 1); }
    if (e.key === "ArrowLeft") { pause(); show(index - 1); }
    if (e.key === " ") { timer ? pause() : play(); e.preventDefault(); }
  });
  timeline();
  reviewList();
  plots();
  toggleOnion(false);
  pause();
  // The address can ask for a state: #frame=N (an index), #step=N, #onion,
  // #autoplay, #review=N (click the list's N-th frame).
  const want = new URLSearchParams(location.hash.slice(1));
  show(Number(want.get("frame") || 0));
  if (want.has("review")) { const a = document.querySelectorAll(".review-frame")[Number(want.get("review"))]; if (a) a.onclick(); }
  for (let k = 0; k < Number(want.get("step") || 0); ++k) $("next").onclick();
  if (want.has("onion")) toggleOnion(true);
  if (want.has("autoplay")) play();
})();
)JS";

}  // namespace

std::string flipbook_html(const Flipbook& book) {
    return std::string("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>inbetween</title>\n<style>") +
           kStyle +
           "</style></head>\n<body data-frame=\"\" data-playing=\"no\" data-onion=\"off\">\n"
           "<h1 id=\"title\"></h1><div id=\"summary\"></div>\n"
           "<div id=\"controls\"><button id=\"prev\" title=\"previous frame (left arrow)\">&#9664; step</button> "
           "<button id=\"play\" title=\"play (space)\">play</button> <button id=\"pause\">pause</button> "
           "<button id=\"next\" title=\"next frame (right arrow)\">step &#9654;</button> "
           "<input id=\"slider\" type=\"range\" min=\"0\" value=\"0\"> "
           "<label><input id=\"onion\" type=\"checkbox\"> onion skin</label><span id=\"label\"></span></div>\n"
           "<div id=\"timeline\"></div><div id=\"review\"></div><div id=\"detail\"></div><div id=\"review-detail\"></div>"
           "<div id=\"views\"></div><div id=\"plots\"></div>\n"
           "<script type=\"application/json\" id=\"book\">" +
           book_json(book) + "</script>\n<script>" + kScript + "</script>\n</body></html>\n";
}

}  // namespace ib
