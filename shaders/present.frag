#version 330 core
// Shows a linear RGBA32F image on an 8-bit window: clamp to [0, 1], then the sRGB transfer
// function (IEC 61966-2-1), the same encoding `lightpack render` uses for PNG files.
// LP_HEAT_MAP: the image holds light counts in R; show them on the ramp of src/heat_map.cpp.
uniform sampler2D image;
uniform float heatMax;
in vec2 v_uv;
out vec4 color;
void main() {
#ifdef LP_HEAT_MAP
  float t = clamp(texture(image, v_uv).r / max(heatMax, 1.0), 0.0, 1.0) * 4.0;
  vec3 stops[5] = vec3[5](vec3(0.0), vec3(0.0, 0.1, 1.0), vec3(0.0, 0.8, 0.1), vec3(1.0, 0.9, 0.0), vec3(1.0, 0.0, 0.0));
  int i = min(int(floor(t)), 3);
  vec3 c = mix(stops[i], stops[i + 1], t - float(i));
#else
  vec3 c = clamp(texture(image, v_uv).rgb, 0.0, 1.0);
#endif
  vec3 encoded = mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
  color = vec4(encoded, 1.0);
}
