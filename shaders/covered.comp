#version 450 core
// C(S') = sum_i D*(x'_i) for every candidate in parallel, reading the cell
// that contains each point (paper Sec. 3.3, "GPU implementation").
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Points { vec2 points[]; };
layout(std430, binding = 1) readonly buffer Offsets { uint offsets[]; };  // n + 1; eligible flag in the top bit
layout(std430, binding = 2) writeonly buffer Covered { float covered[]; };
uniform sampler2D density;
uniform vec2 origin;
uniform float h;
uniform ivec2 cells;
uniform uint count;
void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= count) return;
    uint begin = offsets[i] & 0x7fffffffu, end = offsets[i + 1u] & 0x7fffffffu;
    if ((offsets[i] & 0x80000000u) == 0u) {
        covered[i] = 0.0;
        return;
    }
    float sum = 0.0;
    for (uint k = begin; k < end; ++k) {
        ivec2 c = ivec2(floor((points[k] - origin) / h));
        if (c.x < 0 || c.y < 0 || c.x >= cells.x || c.y >= cells.y) continue;
        sum += texelFetch(density, c, 0).r;
    }
    covered[i] = sum;
}
