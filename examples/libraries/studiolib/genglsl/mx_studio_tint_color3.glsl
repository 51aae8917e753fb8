// studio_tint for genglsl: mix(in, in * tint, amount). Arguments follow the nodedef's input order, then the
// output; "in" is a GLSL keyword, so the colour argument is called "color".
void mx_studio_tint_color3(vec3 color, vec3 tint, float amount, out vec3 result)
{
    result = mix(color, color * tint, amount);
}
