#version 330 core
// A headlight (the light sits at the eye) with two-sided diffuse, so the bone
// reads at any angle and from inside a hole; metal gets a tinted highlight and
// the selected plate a glowing rim. A plate coloured by gap takes its base
// colour from its gap: uGapTouch at 0 mm, shading to uGapFar at uGapRedAt mm,
// uGapNotMeasured where no gap was measured (blended across the border).
in vec3 vPositionEye;
in vec3 vNormalEye;
in vec2 vGap;

uniform vec3 uColor;
uniform float uAmbient;
uniform float uSpecular;
uniform float uShininess;
uniform float uMetallic; // 0: white highlight (bone), 1: highlight in the base colour
uniform vec3 uEmissive;
uniform vec3 uRim;
uniform int uGapMode; // 1: colour by vGap
uniform float uGapRedAt;
uniform vec3 uGapTouch;
uniform vec3 uGapFar;
uniform vec3 uGapNotMeasured;
uniform float uOpacity; // 1: opaque; less for the mirrored bone drawn as a ghost

out vec4 fragColor;

void main()
{
    vec3 base = uColor;
    if (uGapMode == 1) {
        // vGap holds (gap, 1) and (0, 0): between them x / y is the measured vertex's gap.
        float gap = vGap.x / max(vGap.y, 1e-6);
        vec3 byGap = mix(uGapTouch, uGapFar, clamp(gap / uGapRedAt, 0.0, 1.0));
        base = mix(uGapNotMeasured, byGap, clamp(vGap.y, 0.0, 1.0));
    }
    vec3 toEye = normalize(-vPositionEye);
    float normalLength = length(vNormalEye);
    vec3 normal = normalLength > 1e-6 ? vNormalEye / normalLength : toEye;
    // With the light at the eye, the half vector is the view vector itself.
    float facing = abs(dot(normal, toEye));
    float diffuse = uAmbient + (1.0 - uAmbient) * facing;
    vec3 highlight = mix(vec3(1.0), base, uMetallic) * uSpecular * pow(facing, uShininess);
    vec3 rim = uRim * pow(1.0 - facing, 2.0);
    fragColor = vec4(base * diffuse + highlight + uEmissive + rim, uOpacity);
}
