#include "GlSkeletonShaders.h"

namespace ms::glsl {

const char *const litVertex = R"(#version 330 core
layout(location = 0) in vec3 a_unit;
uniform mat4 u_viewProjection;
uniform mat4 u_model;  // rotation and translation only
uniform vec3 u_shape;  // tube: radius at 0, radius at 1, length; sphere: radius
uniform int u_tube;
out vec3 v_normal;
out vec3 v_world;
void main()
{
    vec3 p;
    vec3 n;
    if (u_tube == 1) {
        float r = mix(u_shape.x, u_shape.y, a_unit.y);
        p = vec3(a_unit.x * r, a_unit.y * u_shape.z, a_unit.z * r);
        n = vec3(a_unit.x, (u_shape.x - u_shape.y) / max(u_shape.z, 1e-6), a_unit.z);
    } else {
        p = a_unit * u_shape.x;
        n = a_unit;
    }
    vec4 world = u_model * vec4(p, 1.0);
    v_world = world.xyz;
    v_normal = mat3(u_model) * n;
    gl_Position = u_viewProjection * world;
}
)";

const char *const litFragment = R"(#version 330 core
in vec3 v_normal;
in vec3 v_world;
uniform vec3 u_color;
uniform vec3 u_eye;
uniform vec3 u_key;
uniform vec3 u_fill;
uniform vec3 u_glowColor;
uniform float u_glow;
out vec4 fragColor;
void main()
{
    vec3 n = normalize(v_normal);
    vec3 v = normalize(u_eye - v_world);
    float hemi = 0.5 + 0.5 * n.y;
    vec3 ambient = mix(vec3(0.22, 0.21, 0.20), vec3(0.46, 0.48, 0.52), hemi);
    float key = max(dot(n, u_key), 0.0);
    float fill = max(dot(n, u_fill), 0.0);
    float spec = pow(max(dot(n, normalize(u_key + v)), 0.0), 48.0) * 0.3;
    float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0) * 0.22;
    vec3 c = u_color * (ambient + 0.7 * key + 0.18 * fill) + vec3(spec + rim);
    fragColor = vec4(mix(c, u_glowColor, u_glow), 1.0);
}
)";

const char *const backgroundVertex = R"(#version 330 core
out float v_height;
void main()
{
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
    v_height = p.y * 0.5 + 0.5;
    gl_Position = vec4(p, 0.999, 1.0);
}
)";

const char *const backgroundFragment = R"(#version 330 core
in float v_height;
uniform vec3 u_top;
uniform vec3 u_bottom;
out vec4 fragColor;
void main()
{
    fragColor = vec4(mix(u_bottom, u_top, smoothstep(0.0, 1.0, v_height)), 1.0);
}
)";

const char *const floorVertex = R"(#version 330 core
layout(location = 0) in vec2 a_corner;
uniform mat4 u_viewProjection;
uniform vec3 u_centre;  // on the floor
uniform vec2 u_radii;   // half extents along x and z
out vec2 v_local;       // -1..1 across the quad
out vec2 v_world;       // x and z
void main()
{
    v_local = a_corner;
    v_world = u_centre.xz + a_corner * u_radii;
    gl_Position = u_viewProjection * vec4(v_world.x, u_centre.y, v_world.y, 1.0);
}
)";

const char *const gridFragment = R"(#version 330 core
in vec2 v_local;
in vec2 v_world;
uniform float u_spacing;   // between minor lines; every tenth line is major
uniform vec2 u_origin;     // where the world's axes cross the floor
uniform vec3 u_lineColor;
out vec4 fragColor;
float lines(vec2 coord, out float crowding)
{
    vec2 width = fwidth(coord);
    vec2 g = abs(fract(coord - 0.5) - 0.5) / max(width, vec2(1e-6));
    crowding = max(width.x, width.y);
    return 1.0 - min(min(g.x, g.y), 1.0);
}
void main()
{
    float crowdMinor, crowdMajor;
    float minor = lines(v_world / u_spacing, crowdMinor);
    float major = lines(v_world / (u_spacing * 10.0), crowdMajor);
    minor *= 1.0 - smoothstep(0.15, 0.45, crowdMinor);
    vec2 axisDistance = abs(v_world - u_origin) / max(fwidth(v_world), vec2(1e-6));
    float axis = 1.0 - min(min(axisDistance.x, axisDistance.y) / 1.5, 1.0);
    float fade = 1.0 - smoothstep(0.45, 1.0, length(v_local));
    float alpha = max(max(minor * 0.16, major * 0.34), axis * 0.5);
    // A faint floor tint under the lines, so the ground reads as a surface.
    float floorTint = 0.05;
    fragColor = vec4(u_lineColor, (alpha + floorTint * (1.0 - alpha)) * fade);
}
)";

const char *const discFragment = R"(#version 330 core
in vec2 v_local;
uniform vec4 u_color;
uniform float u_ring;  // 0: a soft filled disc (shadow); 1: a ring (contact)
out vec4 fragColor;
void main()
{
    float r = length(v_local);
    float disc = 1.0 - smoothstep(0.0, 1.0, r);
    disc = disc * disc;
    float ring = smoothstep(0.62, 0.78, r) * (1.0 - smoothstep(0.82, 1.0, r));
    fragColor = vec4(u_color.rgb, u_color.a * mix(disc, ring, u_ring));
}
)";

} // namespace ms::glsl
