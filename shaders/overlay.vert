#version 330 core
// Flat 2D shapes already in normalized device coordinates (the orientation inset).
layout(location = 0) in vec2 aPosition;
layout(location = 1) in vec4 aColor;

out vec4 vColor;

void main()
{
    vColor = aColor;
    gl_Position = vec4(aPosition, 0.0, 1.0);
}
