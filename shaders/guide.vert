#version 330 core
// Span strips and screw axes: flat-coloured triangles in world space (lines
// widened on the CPU to a fixed width in pixels).
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec4 aColor;

uniform mat4 uView;
uniform mat4 uProjection;

out vec4 vColor;

void main()
{
    vColor = aColor;
    gl_Position = uProjection * uView * vec4(aPosition, 1.0);
}
