// The spotlight explorer: spotF = clamp((spotDot - cosOuter) / (cosInner - cosOuter), 0, 1) on a
// plane and a ball (apps/lightpack/explore/spotlight_model.hpp is the model).
import { runExplorer } from "./explorer.js";

const controls = [
  { name: "design", label: "design by angle (cos inner = 2 cos Y − cos Z)", type: "design",
    fields: ["half at Y (deg)", "dark beyond Z (deg)"], initial: "25,30" },
  { name: "outerAngle", label: "outerAngle (deg)", type: "range", min: 0.5, max: 90 },
  { name: "innerAngle", label: "innerAngle (deg)", type: "range", min: 0, max: 90 },
  { name: "hardEdge", label: "hard edge (innerAngle = outerAngle)", type: "checkbox" },
  { name: "position", label: "position", type: "vec3", min: -6, max: 6 },
  { name: "direction", label: "direction", type: "vec3", min: -1, max: 1 },
  { name: "color", label: "color", type: "color" },
  { name: "intensity", label: "intensity", type: "range", min: 0, max: 10 },
];

runExplorer({
  formula: "spotF = clamp((spotDot − cosOuter) / (cosInner − cosOuter), 0, 1), spotDot = dot(−L, axis). <em>gltf</em>: KHR_lights_punctual squares it.",
  model: "SpotlightPage",
  controls,
  view(result) {
    const hard = result.settings.find(([name]) => name === "hardEdge")[1] === "1";
    window.lightpackPage.inputs.get("innerAngle").setDisabled(hard);
    document.getElementById("readout").textContent = hard
      ? "Hard edge: the packer keeps cosInner - cosOuter = 1e-4, so the same clamp is a step at the outer angle: " +
        "the lecture's spotF = float(spotDot >= cosineMaxSpotAngle)."
      : "Fade: spotF falls linearly in cosine from 1 at the inner angle to 0 at the outer angle." +
        (result.designChanged ? " (The angles have changed since the design.)" : "");
    return {
      yMax: 1.1,
      xLabel: "deg from axis",
      markers: [{ x: result.inner, label: `inner ${result.inner.toPrecision(3)}°, cos ${result.cosInner.toFixed(4)}` },
                { x: result.outer, label: `outer ${result.outer.toPrecision(3)}°, cos ${result.cosOuter.toFixed(4)}` },
                ...result.designMarkers],
    };
  },
});
