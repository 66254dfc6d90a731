#version 330 core
// A filled disc with a dark outline, readable on ivory bone and on gold.
uniform vec3 uColor;
uniform vec3 uOutline;

out vec4 fragColor;

void main()
{
    float radius = length(gl_PointCoord * 2.0 - 1.0);
    if (radius > 1.0) {
        discard;
    }
    fragColor = vec4(radius > 0.7 ? uOutline : uColor, 1.0);
}
