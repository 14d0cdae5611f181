// The light-count heat map's ramp, the one definition lightpack has (the viewer's heat map and
// `lightpack render --debug light-count` PNGs both draw through it): linear RGB from black (0
// lights) through blue, green and yellow to red (maxCount or more), each stop a quarter apart.
// maxCount below 1 is taken as 1, so an image whose largest count is 0 stays black.
vec3 lp_heatMap(float count, float maxCount) {
  float t = clamp(count / max(maxCount, 1.0), 0.0, 1.0) * 4.0;
  vec3 stops[5] = vec3[5](vec3(0.0), vec3(0.0, 0.1, 1.0), vec3(0.0, 0.8, 0.1), vec3(1.0, 0.9, 0.0), vec3(1.0, 0.0, 0.0));
  int i = min(int(floor(t)), 3);
  return mix(stops[i], stops[i + 1], t - float(i));
}
