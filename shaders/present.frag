#version 330 core
// Shows a linear RGBA32F image on an 8-bit window: clamp to [0, 1], then the sRGB transfer
// function (IEC 61966-2-1), the same encoding `lightpack render` uses for PNG files.
uniform sampler2D image;
in vec2 v_uv;
out vec4 color;
void main() {
  vec3 c = clamp(texture(image, v_uv).rgb, 0.0, 1.0);
  vec3 encoded = mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
  color = vec4(encoded, 1.0);
}
