#version 450 core
// A quad over a pixel rectangle (x0, y0, x1, y1), image coordinates.
uniform vec4 rect;
uniform vec2 viewport;
void main() {
    vec2 pos = vec2((gl_VertexID & 1) == 0 ? rect.x : rect.z, (gl_VertexID & 2) == 0 ? rect.y : rect.w);
    gl_Position = vec4(pos / viewport * 2.0 - 1.0, 0.0, 1.0);
}
