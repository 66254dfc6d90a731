#version 330 core
// A headlight (the light sits at the eye) with two-sided diffuse, so the bone
// reads at any angle and from inside a hole; metal gets a tinted highlight and
// the selected plate a glowing rim.
in vec3 vPositionEye;
in vec3 vNormalEye;

uniform vec3 uColor;
uniform float uAmbient;
uniform float uSpecular;
uniform float uShininess;
uniform float uMetallic; // 0: white highlight (bone), 1: highlight in the base colour
uniform vec3 uEmissive;
uniform vec3 uRim;

out vec4 fragColor;

void main()
{
    vec3 toEye = normalize(-vPositionEye);
    float normalLength = length(vNormalEye);
    vec3 normal = normalLength > 1e-6 ? vNormalEye / normalLength : toEye;
    // With the light at the eye, the half vector is the view vector itself.
    float facing = abs(dot(normal, toEye));
    float diffuse = uAmbient + (1.0 - uAmbient) * facing;
    vec3 highlight = mix(vec3(1.0), uColor, uMetallic) * uSpecular * pow(facing, uShininess);
    vec3 rim = uRim * pow(1.0 - facing, 2.0);
    fragColor = vec4(uColor * diffuse + highlight + uEmissive + rim, 1.0);
}
