#version 330 core
// Baseline markers and the plate centre as round point sprites, lifted toward
// the eye so they stay on top of the bone (and the plate over it) around them,
// while the far side of the skull still hides them.
layout(location = 0) in vec3 aPosition;

uniform mat4 uView;
uniform mat4 uProjection;
uniform float uDiameter;      // pixels
uniform float uLift;          // mm toward the eye
uniform float uLiftPerPixel;  // extra lift per pixel of sprite radius, per mm of depth

void main()
{
    vec4 positionEye = uView * vec4(aPosition, 1.0);
    float depth = max(-positionEye.z, 1e-3);
    float lift = uLift + uLiftPerPixel * 0.5 * uDiameter * depth;
    positionEye.xyz += normalize(-positionEye.xyz) * min(lift, 0.5 * depth);
    gl_Position = uProjection * positionEye;
    gl_PointSize = uDiameter;
}
