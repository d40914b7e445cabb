#version 450 core
// One instance per stroke segment: a quad around the capsule of the segment
// p0-p1 with radii r0, r1 (px, y down, origin top-left of the image).
layout(location = 0) in vec4 segment;  // p0.xy, p1.xy
layout(location = 1) in vec2 radius;   // r0, r1
uniform vec2 viewport;                 // image size, px
flat out vec4 v_segment;
flat out vec2 v_radius;
void main() {
    vec2 p0 = segment.xy, p1 = segment.zw;
    float r = max(radius.x, radius.y) + 1.0;
    vec2 lo = min(p0, p1) - vec2(r), hi = max(p0, p1) + vec2(r);
    vec2 pos = vec2((gl_VertexID & 1) == 0 ? lo.x : hi.x, (gl_VertexID & 2) == 0 ? lo.y : hi.y);
    v_segment = segment;
    v_radius = radius;
    // Image row y is GL row y: the read-back needs no flip.
    gl_Position = vec4(pos / viewport * 2.0 - 1.0, 0.0, 1.0);
}
