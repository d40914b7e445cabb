#version 450 core
// One instance per resampled stroke point: a quad over the cells of its
// Gaussian stamp (centres within 3 sigma in x and y), in grid pixels.
layout(location = 0) in vec4 sample_point;  // x, y (canvas px), weight x scale, attribute
uniform vec2 origin;   // grid origin, canvas px
uniform float h;       // cell size, px
uniform vec2 cells;    // nx, ny
uniform float support; // 3 sigma, px
flat out vec4 v_sample;
void main() {
    vec2 lo = sample_point.xy - vec2(support), hi = sample_point.xy + vec2(support);
    vec2 pos = vec2((gl_VertexID & 1) == 0 ? lo.x : hi.x, (gl_VertexID & 2) == 0 ? lo.y : hi.y);
    v_sample = sample_point;
    gl_Position = vec4((pos - origin) / h / cells * 2.0 - 1.0, 0.0, 1.0);
}
