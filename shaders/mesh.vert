#version 330 core
// Bone and plates: positions and normals into eye space for headlight shading;
// a plate coloured by gap also passes on its gap to the bone.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aGap; // (gap in mm, 1), or (0, 0) where none was measured

uniform mat4 uView;
uniform mat4 uProjection;

out vec3 vPositionEye;
out vec3 vNormalEye;
out vec2 vGap;

void main()
{
    vec4 positionEye = uView * vec4(aPosition, 1.0);
    vPositionEye = positionEye.xyz;
    // The view is a rigid motion, so its upper 3x3 turns normals correctly.
    vNormalEye = mat3(uView) * aNormal;
    vGap = aGap;
    gl_Position = uProjection * positionEye;
}
