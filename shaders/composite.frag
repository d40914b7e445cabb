#version 450 core
// One stroke's coverage composited over the image in its colour
// (premultiplied alpha, "over").
uniform sampler2D coverage;
uniform vec4 color;  // straight RGBA in [0, 1]
out vec4 result;
void main() {
    float a = color.a * texelFetch(coverage, ivec2(gl_FragCoord.xy), 0).r;
    result = vec4(color.rgb * a, a);
}
