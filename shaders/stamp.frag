#version 450 core
// The stamp's value at this cell's centre: w G_sigma(c - p) into density (r)
// and w attribute G_sigma(c - p) into the attribute map (g); additive blending
// sums the stamps (negative weights subtract).
flat in vec4 v_sample;
uniform vec2 origin;
uniform float h;
uniform float sigma;
out vec4 result;
void main() {
    vec2 c = origin + gl_FragCoord.xy * h;
    vec2 d = c - v_sample.xy;
    float g = v_sample.z * exp(-dot(d, d) / (2.0 * sigma * sigma)) / (6.28318530718 * sigma * sigma);
    result = vec4(g, g * v_sample.w, 0.0, 0.0);
}
