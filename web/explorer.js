// An explorer page: HTML controls for the settings of one of lightpack's explorer models, the
// model's CPU-reference curves as an SVG plot and the 3D view drawn by the library's renderer.
// The settings live in the URL (the desktop tools' --set names), so a configuration is a link.
import { colorSetting, fitCanvas, frameScheduler, hexOf, plot, settingsFromUrl, showPacked, startLightpack,
         writeUrl } from "./page.js";

const SLIDER_STEPS = 1000;
// Logarithmic sliders (as the desktop's): position t in [0, 1] to min + (max - min)(10^3t - 1)/999.
const fromLog = (t, min, max) => min + ((max - min) * (Math.pow(10, 3 * t) - 1)) / 999;
const toLog = (v, min, max) => Math.log10(1 + (999 * (v - min)) / (max - min)) / 3;
// The shortest decimal that is the same float as `text` (the model's settings are 32-bit floats).
export function shortest(text) {
  const value = Math.fround(+text);
  for (let digits = 1; digits < 9; ++digits) {
    if (Math.fround(+value.toPrecision(digits)) === value) return `${+value.toPrecision(digits)}`;
  }
  return `${value}`;
}

function numberControl(control, onChange) {
  const row = document.createElement("div");
  row.className = "control";
  const id = `c-${control.name.replace(/\W/g, "-")}`;
  row.innerHTML = `<label for="${id}">${control.label}</label><input id="${id}" type="range" min="0" max="${SLIDER_STEPS}"
    name="${control.name}"><input type="number" step="any" aria-label="${control.label} value">`;
  const [range, number] = row.querySelectorAll("input");
  const log = control.type === "log";
  const toSlider = (v) => Math.round(SLIDER_STEPS * (log ? toLog(v, control.min, control.max) : (v - control.min) / (control.max - control.min)));
  const fromSlider = (p) => (log ? fromLog(p / SLIDER_STEPS, control.min, control.max) : control.min + ((control.max - control.min) * p) / SLIDER_STEPS);
  range.addEventListener("input", () => {
    number.value = +fromSlider(+range.value).toPrecision(5);
    onChange();
  });
  number.addEventListener("change", onChange);
  return { row, read: () => number.value, write: (text) => { number.value = shortest(text); range.value = toSlider(+text); },
           setDisabled: (off) => { range.disabled = off; number.disabled = off; } };
}

function colorControl(control, onChange) {
  const row = document.createElement("div");
  row.className = "control";
  const id = `c-${control.name}`;
  row.innerHTML = `<label for="${id}">${control.label}</label><input id="${id}" type="color" name="${control.name}">`;
  const input = row.querySelector("input");
  // The exact value until the picker changes it: a picker holds 8 bits a channel, the model floats.
  let value = "1,1,1";
  input.addEventListener("input", () => {
    value = colorSetting(input.value);
    onChange();
  });
  return { row, read: () => value, write: (text) => { value = text; input.value = hexOf(text.split(",").map(Number)); } };
}

function checkControl(control, onChange) {
  const row = document.createElement("div");
  row.className = "control";
  const id = `c-${control.name}`;
  row.innerHTML = `<input id="${id}" type="checkbox" name="${control.name}"><label for="${id}">${control.label}</label>`;
  const input = row.querySelector("input");
  input.addEventListener("change", onChange);
  return { row, read: () => (input.checked ? "1" : "0"), write: (text) => { input.checked = +text !== 0; } };
}

// Three sliders for "x,y,z".
function vec3Control(control, onChange) {
  const parts = ["x", "y", "z"].map((axis) => numberControl({ ...control, name: `${control.name}.${axis}`,
                                                               label: `${control.label} ${axis}` }, onChange));
  const row = document.createElement("fieldset");
  row.innerHTML = `<legend>${control.label}</legend>`;
  parts.forEach((p) => row.appendChild(p.row));
  return { row, read: () => parts.map((p) => p.read()).join(","),
           write: (text) => text.split(",").forEach((v, i) => parts[i].write(v)) };
}

// A design by distance (or by angle): number fields and a solve button that sends their values as
// one setting. read() is the design the model last accepted, so other edits keep it (the model
// shows its markers while the terms still meet it).
function designControl(control, onChange, applyNow) {
  const row = document.createElement("fieldset");
  row.innerHTML = `<legend>${control.label}</legend>` + control.fields.map((label, i) =>
    `<div class="control"><label for="c-${control.name}-${i}">${label}</label><input id="c-${control.name}-${i}"
      type="number" step="any"></div>`).join("") + `<button type="button">solve</button>`;
  const fields = [...row.querySelectorAll("input")];
  const fill = (text) => text.split(",").forEach((v, i) => { fields[i].value = shortest(v); });
  fill(control.initial);
  let accepted = "";
  // Trailing empty fields are left out (an optional distance); an empty one inside stays, for the
  // model to name.
  const typed = () => {
    const values = fields.map((f) => f.value);
    while (values.length && values.at(-1) === "") values.pop();
    return values.join(",");
  };
  row.querySelector("button").addEventListener("click", () => applyNow(control.name, typed()));
  return { row, read: () => accepted, write: (text) => {
    // Only a newly accepted design refills the fields: after a refused one they keep what was typed.
    if (text && text !== accepted) { fields.forEach((f) => { f.value = ""; }); fill(text); }
    accepted = text;
  } };
}

const MAKERS = { range: numberControl, log: numberControl, color: colorControl, checkbox: checkControl, vec3: vec3Control,
                 design: designControl };

/**
 * Runs an explorer page. `model`: the page class's name in lightpack.js; `formula`: the text
 * above the controls (HTML); `controls`: [{name,
 * label, type, min, max}] in the model's setting names (a "design": {fields, initial}); `view(result)`: the plot's {yMax,
 * markers, xLabel} and the page's own readouts for a model answer; `extra(form, apply)`: controls
 * of the page's own (the attenuation presets).
 */
export async function runExplorer({ model, formula, controls, view, extra }) {
  document.getElementById("formula").innerHTML = formula;
  const lightpack = await startLightpack();
  const canvas = document.getElementById("view");
  const page = new lightpack[model]("#view");
  window.lightpackPage = { frames: 0, errors: [], model: null };
  window.lightpackPageScene = () => page.sceneJson();  // the scene as drawn, as scene JSON
  const form = document.getElementById("controls");
  const inputs = new Map();
  let pendingExtra = [];

  const draw = frameScheduler(() => {
    const message = page.draw(...fitCanvas(canvas));
    if (message) window.lightpackPage.errors.push(message);
    window.lightpackPage.frames += 1;
    if (window.lightpackPage.frames === 1) window.lightpackPage.firstRenderMs = performance.now();
  });

  const update = (settings) => {
    const result = JSON.parse(page.update(JSON.stringify(settings)));
    for (const [name, value] of result.settings) inputs.get(name)?.write(value);
    document.getElementById("message").textContent = result.error;
    const shown = view(result);
    plot(document.getElementById("plot"), result.xs, result.curves, shown.yMax, shown.markers, shown.xLabel);
    showPacked(document.getElementById("packed"), result.packed);
    writeUrl(result.settings);
    window.lightpackPage.model = result;
    draw();
  };
  const onChange = () => {
    const settings = [...inputs].map(([name, control]) => [name, control.read()]);
    update([...settings, ...pendingExtra]);
    pendingExtra = [];
  };

  // A one-off setting applied after the others (a preset, a design's solve).
  const applyNow = (name, value) => { pendingExtra = [[name, value]]; onChange(); };
  if (extra) extra(form, applyNow);
  for (const control of controls) {
    const made = MAKERS[control.type](control, onChange, applyNow);
    inputs.set(control.name, made);
    form.appendChild(made.row);
  }
  window.lightpackPage.inputs = inputs;
  new ResizeObserver(draw).observe(canvas);
  update(settingsFromUrl());
  document.getElementById("status").textContent = "";
}
