#version 450 core
// Analytic anti-aliased coverage of a capsule whose radius varies linearly
// along the segment (round caps and joins come from the capsules).
flat in vec4 v_segment;
flat in vec2 v_radius;
out vec4 coverage;
void main() {
    vec2 p = gl_FragCoord.xy;
    vec2 a = v_segment.xy, ab = v_segment.zw - v_segment.xy;
    float len2 = dot(ab, ab);
    float u = len2 > 0.0 ? clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    float d = length(p - (a + u * ab));
    float r = mix(v_radius.x, v_radius.y, u);
    // Lines thinner than a pixel keep their ink by fading, not by widening.
    float w = max(2.0 * r, 1.0);
    float c = clamp(0.5 * w + 0.5 - d, 0.0, 1.0) * min(2.0 * r, 1.0);
    coverage = vec4(c);
}
