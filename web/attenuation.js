// The attenuation explorer: the lecture's f(d) = min(1, 1 / (d (d A2 + A1) + A0)) for one point
// light over a plane (apps/lightpack/explore/attenuation_model.hpp is the model).
import { runExplorer, shortest } from "./explorer.js";

const controls = [
  { name: "design", label: "design by distance (d3 optional: 1/256 there, and the range)", type: "design",
    fields: ["full until d1", "half at d2", "dark by d3"], initial: "2,5" },
  { name: "A0", label: "A0 constant", type: "log", min: 0, max: 10 },
  { name: "A1", label: "A1 linear", type: "log", min: 0, max: 2 },
  { name: "A2", label: "A2 quadratic", type: "log", min: 0, max: 2 },
  { name: "color", label: "color", type: "color" },
  { name: "intensity", label: "intensity", type: "range", min: 0, max: 20 },
  { name: "height", label: "height", type: "range", min: 0.05, max: 10 },
  { name: "range", label: "range (0 = none)", type: "range", min: 0, max: 200 },
  { name: "maxDistance", label: "plot to", type: "log", min: 1, max: 500 },
];

// The preset table (Ogre3D's by range): choosing one sets A0, A1, A2 and the plot's reach.
function presets(form, apply) {
  const row = document.createElement("div");
  row.className = "control";
  row.innerHTML = `<label for="preset">preset</label><select id="preset" name="preset"><option value="">custom</option></select>`;
  form.appendChild(row);
  const select = row.querySelector("select");
  select.addEventListener("change", () => select.value && apply("preset", select.value));
  window.lightpackPresetSelect = select;
}

runExplorer({
  formula: "f = min(1, 1 / (d (d A2 + A1) + A0)): Horner's rule, clamped to at most 1. <em>gltf</em>: KHR_lights_punctual's 1 / d² with its range window, for comparison.",
  model: "AttenuationPage",
  controls,
  extra: presets,
  view(result) {
    const select = window.lightpackPresetSelect;
    if (select.options.length === 1) {
      for (const p of result.presets) select.add(new Option(`range ${p.range} : (${p.terms.map(shortest).join(", ")})`, p.range));
    }
    select.value = result.preset ?? "";
    document.getElementById("readout").textContent =
      `f × max(color × intensity) < 1/256 beyond d = ${result.below256.toPrecision(4)}; ` +
      `< 1/1024 beyond d = ${result.below1024.toPrecision(4)}`;
    if (result.designChanged) document.getElementById("readout").textContent += " (the terms have changed since the design)";
    return { yMax: 1.5, markers: result.designMarkers, xLabel: "distance" };
  },
});
