// The scene viewer: opens a scene JSON file with its assets, or a glTF file, dropped on the page,
// picked with the file inputs or named by the URL (?scene=examples/four-lights.json); orbits the
// camera with the pointer, the wheel or the keyboard; edits the lights. The URL keeps the scene's
// address, the renderer and every edit (repeated "set=NAME=VALUE", the desktop's --set).
import { colorSetting, fitCanvas, frameScheduler, hexOf, settingsFromUrl, startLightpack, writeUrl } from "./page.js";

const SCENE_FILE = /\.(json|gltf|glb)$/i;
const ASSET = /^[^:?#]+\.(obj|mtl|png|jpe?g|bin|gltf|glb|hdr|exr|ktx2?)$/i;  // relative file names a scene refers to

const lightpack = await startLightpack();
const canvas = document.getElementById("view");
const viewer = new lightpack.ViewerPage("#view");
window.lightpackPage = { frames: 0, errors: [], scene: null, renderer: null };
window.lightpackPageScene = () => viewer.sceneJson();  // the scene as drawn, as scene JSON
const message = document.getElementById("message");
let edits = [];        // [NAME, VALUE] in the order made (the URL's "set")
let source = {};       // the URL's scene, renderer and samples per pixel
let folder = 0;        // each opened scene gets a fresh folder in the module's file system
let opened = "";       // the open scene's path there (a renderer change reopens it)

const draw = frameScheduler(() => {
  if (!window.lightpackPage.scene) return;
  const error = viewer.draw(...fitCanvas(canvas));
  if (error) window.lightpackPage.errors.push(error);
  window.lightpackPage.frames += 1;
  if (window.lightpackPage.frames === 1) window.lightpackPage.firstRenderMs = performance.now();
});

function saveUrl() {
  const settings = Object.entries(source).filter(([, v]) => v).concat(edits.map(([n, v]) => ["set", `${n}=${v}`]));
  writeUrl(settings);
}

// Every relative file name in a scene or .gltf text: the files it needs beside it.
function referencedFiles(text) {
  const names = new Set();
  JSON.parse(text, (key, value) => {
    if (typeof value === "string" && ASSET.test(value) && !value.startsWith("/")) names.add(value);
    return value;
  });
  return [...names];
}

// Writes `files` ({relative path: Uint8Array}) into a fresh folder and opens `sceneName` there.
function openFiles(files, sceneName) {
  const dir = `/scenes/${++folder}`;
  for (const [name, bytes] of Object.entries(files)) {
    const path = `${dir}/${name}`;
    lightpack.FS.mkdirTree(path.slice(0, path.lastIndexOf("/")));
    lightpack.FS.writeFile(path, bytes);
  }
  return reopen(`${dir}/${sceneName}`);
}

// Opens the scene file at `path` of the module's file system with the chosen renderer, and
// applies the edits made so far.
function reopen(path) {
  const result = JSON.parse(viewer.open(path, document.getElementById("renderer").value));
  message.textContent = result.error || result.warnings.join("\n");
  opened = result.error ? "" : path;
  if (result.error) return false;
  window.lightpackPage.renderer = result.renderer;
  window.lightpackPage.environmentPrefilterMs = result.environmentPrefilterMs;
  const ownFile = result.scene?.environment?.file;
  panoramas = new Set(ownFile && ownFile !== "neutral" ? [ownFile] : []);
  for (const [name, value] of edits) apply(name, value, false);
  showScene();
  return true;
}

async function openUrl(url) {
  const response = await fetch(url);
  if (!response.ok) return (message.textContent = `${url}: ${response.status} ${response.statusText}`);
  const bytes = new Uint8Array(await response.arrayBuffer());
  const name = url.split("/").pop();
  const files = { [name]: bytes };
  if (!/\.glb$/i.test(name)) {
    for (const file of referencedFiles(new TextDecoder().decode(bytes))) {
      const asset = await fetch(new URL(file, new URL(url, location.href)));
      if (asset.ok) files[file] = new Uint8Array(await asset.arrayBuffer());
    }
  }
  source.scene = url;
  if (openFiles(files, name)) saveUrl();
}

// Files from an input or a drop, as [relative path, File]: a picked folder's paths start below
// the folder; a dropped folder is walked (webkitGetAsEntry) with its subfolders.
async function droppedFiles(items) {
  const walk = async (entry, path) => {
    if (entry.isFile) return [[path, await new Promise((ok, fail) => entry.file(ok, fail))]];
    const reader = entry.createReader(), children = [];
    for (let batch; (batch = await new Promise((ok, fail) => reader.readEntries(ok, fail))).length;) children.push(...batch);
    return (await Promise.all(children.map((child) => walk(child, path ? `${path}/${child.name}` : child.name)))).flat();
  };
  const entries = [...items].map((item) => item.webkitGetAsEntry?.()).filter(Boolean);
  return (await Promise.all(entries.map((entry) => walk(entry, entry.isFile ? entry.name : "")))).flat();
}
const pickedFiles = (list) => [...list].map((f) => [f.webkitRelativePath.split("/").slice(1).join("/") || f.name, f]);

// The scene file first found, its assets by relative path (from a folder) or by name (files
// picked one by one, wherever the scene says they are).
async function openLocal(named) {
  const picked = await Promise.all(named.map(async ([name, f]) => [name, new Uint8Array(await f.arrayBuffer())]));
  // A scene JSON first: a folder of one may hold glTF meshes too.
  const scene = picked.find(([name]) => /\.json$/i.test(name)) ?? picked.find(([name]) => SCENE_FILE.test(name));
  if (!scene) return (message.textContent = "no scene among these files: pick a .json, .gltf or .glb file");
  const files = Object.fromEntries(picked);
  if (!/\.glb$/i.test(scene[0])) {
    for (const wanted of referencedFiles(new TextDecoder().decode(scene[1]))) {
      const match = picked.find(([name]) => name === wanted || name.split("/").pop() === wanted.split("/").pop());
      if (match) files[wanted] = match[1];
    }
  }
  source.scene = "";
  edits = [];
  if (openFiles(files, scene[0])) saveUrl();
}

// NAME=VALUE on the open scene. `record`: a user's edit, kept in the URL, and the message line is
// its own (an edit of the environment may leave a note, such as why it is not shown); edits
// replayed on a reopen leave the open's warnings in place unless one fails.
function apply(name, value, record = true) {
  const error = viewer.set(name, value);
  if (error) message.textContent = error;
  if (error) return false;
  if (record) {
    message.textContent = name.startsWith("environment") ? viewer.environmentProblem() : "";
    edits = edits.filter(([n]) => n !== name).concat([[name, value]]);
    saveUrl();
  }
  draw();
  return true;
}

// One light's controls: colour, intensity, and position or direction, by the scene format's paths.
function lightControls(light, i) {
  const box = document.createElement("fieldset");
  box.className = "light";
  box.innerHTML = `<legend>light ${i}: ${light.type}</legend>`;
  const add = (html, field, read) => {
    const row = document.createElement("div");
    row.className = "control";
    row.innerHTML = html;
    const input = row.querySelector("input");
    input.addEventListener("change", () => apply(`lights[${i}].${field}`, read(input)));
    input.addEventListener("input", () => input.type !== "text" && apply(`lights[${i}].${field}`, read(input)));
    box.appendChild(row);
  };
  add(`<label for="l${i}-color">color</label><input id="l${i}-color" type="color" value="${hexOf(light.color ?? [1, 1, 1])}">`,
      "color", (input) => colorSetting(input.value));
  add(`<label for="l${i}-intensity">intensity</label><input id="l${i}-intensity" type="range" min="0" max="20" step="0.01"
       value="${light.intensity ?? 1}">`, "intensity", (input) => input.value);
  const field = light.type === "directional" ? "direction" : "position";
  add(`<label for="l${i}-${field}">${field} (x,y,z)</label><input id="l${i}-${field}" type="text"
       value="${(light[field] ?? [0, 0, 0]).join(",")}">`, field, (input) => input.value);
  return box;
}

// The environment's controls show the scene's: its panorama (a file of its own is offered beside
// none and the studio), intensity, rotation and background; without one, only the choice of light.
const ENVIRONMENT_DEFAULTS = { intensity: 1, rotation: 0, background: "blurred" };  // docs/environment.md
let panoramas = new Set();  // the open scene's own panorama and those opened here, offered beside none and the studio

// The environment's controls show the scene's: its panorama (the scene's own, and those opened
// here, are offered beside none and the studio), intensity, rotation and background (the writer leaves
// out defaults); without one, only the choice of light.
function showEnvironment(environment) {
  const file = document.getElementById("env-file");
  for (const option of [...file.options]) if (!["none", "neutral"].includes(option.value)) option.remove();
  for (const name of new Set([...panoramas, environment?.file])) {
    if (name && name !== "neutral") file.add(new Option(name, name));
  }
  file.value = environment ? environment.file : "none";
  const fields = { "env-intensity": "intensity", "env-rotation": "rotation", "env-background": "background" };
  for (const [id, key] of Object.entries(fields)) {
    const input = document.getElementById(id);
    input.disabled = !environment;
    if (environment) input.value = environment[key] ?? ENVIRONMENT_DEFAULTS[key];
  }
}

// A new environment light: `file` ("none" for none) with the current intensity, rotation and
// background (read from the scene as drawn, so a slider's last edit is kept), which it carries
// in the URL in place of the separate edits.
function chooseEnvironment(file) {
  const current = JSON.parse(viewer.sceneJson()).environment;
  const chosen = file === "none" ? null : { ...(current ?? {}), file };
  if (!apply("environment", JSON.stringify(chosen))) return;
  edits = edits.filter(([n]) => !n.startsWith("environment."));
  saveUrl();
  showScene();
}
document.getElementById("env-file").addEventListener("change", (e) => chooseEnvironment(e.target.value));
// A panorama picked here goes beside the open scene (paths stay inside its folder) and lights it;
// one replacing a file of the same name is read again.
document.getElementById("env-open").addEventListener("change", async (e) => {
  const [file] = e.target.files;
  e.target.value = "";  // picking the same file again is a change too
  if (!file || !opened) return;
  lightpack.FS.writeFile(`${opened.slice(0, opened.lastIndexOf("/"))}/${file.name}`, new Uint8Array(await file.arrayBuffer()));
  viewer.reloadEnvironment();
  panoramas.add(file.name);
  chooseEnvironment(file.name);
});
for (const [id, key] of [["env-intensity", "intensity"], ["env-rotation", "rotation"], ["env-background", "background"]]) {
  document.getElementById(id).addEventListener("input", (e) => apply(`environment.${key}`, e.target.value));
}

function showScene() {
  const scene = JSON.parse(viewer.sceneJson());
  window.lightpackPage.scene = scene;
  showEnvironment(scene.environment);
  const list = document.getElementById("lights");
  list.replaceChildren(...(scene.lights ?? []).map(lightControls));
  document.getElementById("info").textContent =
    `${(scene.lights ?? []).length} lights, ${(scene.objects ?? []).length} objects; renderer: ${window.lightpackPage.renderer}`;
  draw();
}

// Orbit: drag to turn about the target, the wheel to come closer; on the canvas, the arrow keys
// turn and + / - zoom. The camera's new position goes into the URL when the motion ends.
function orbit(yaw, pitch, zoom) {
  viewer.orbit(yaw, pitch, zoom);
  draw();
}
function keepCamera() {
  if (!window.lightpackPage.scene) return;
  const camera = JSON.parse(viewer.sceneJson()).camera;
  edits = edits.filter(([n]) => n !== "camera.position").concat([["camera.position", camera.position.join(",")]]);
  saveUrl();
}
canvas.addEventListener("pointerdown", (e) => canvas.setPointerCapture(e.pointerId));
canvas.addEventListener("pointermove", (e) => canvas.hasPointerCapture(e.pointerId) && orbit(-e.movementX * 0.4, e.movementY * 0.4, 1));
canvas.addEventListener("pointerup", keepCamera);
canvas.addEventListener("wheel", (e) => { e.preventDefault(); orbit(0, 0, Math.exp(e.deltaY * 0.001)); keepCamera(); }, { passive: false });
canvas.addEventListener("keydown", (e) => {
  const moves = { ArrowLeft: [5, 0, 1], ArrowRight: [-5, 0, 1], ArrowUp: [0, 5, 1], ArrowDown: [0, -5, 1], "+": [0, 0, 0.9], "-": [0, 0, 1.1] };
  if (!moves[e.key]) return;
  e.preventDefault();
  orbit(...moves[e.key]);
  keepCamera();
});

for (const id of ["files", "folder"]) document.getElementById(id).addEventListener("change", (e) => openLocal(pickedFiles(e.target.files)));
const drop = document.getElementById("drop");
document.addEventListener("dragover", (e) => { e.preventDefault(); drop.classList.add("over"); });
document.addEventListener("dragleave", () => drop.classList.remove("over"));
document.addEventListener("drop", async (e) => {
  e.preventDefault();
  drop.classList.remove("over");
  // Read both before the first await: the drop's data is gone once the handler returns.
  const { items, files } = e.dataTransfer;
  const walked = items?.length ? await droppedFiles(items) : [];
  openLocal(walked.length ? walked : pickedFiles(files));
});
document.getElementById("renderer").addEventListener("change", (e) => {
  source.renderer = e.target.value === "auto" ? "" : e.target.value;
  if (opened && reopen(opened)) saveUrl();
});
// Anti-aliasing: 4 samples per pixel by default (as lightpack render), 1 for none; in the URL.
function setSamples(value) {
  const error = viewer.setSamples(Number(value));
  message.textContent = error;
  if (error) return;
  source.samples = value === "4" ? "" : value;
  draw();
}
document.getElementById("samples").addEventListener("change", (e) => { setSamples(e.target.value); saveUrl(); });
document.getElementById("save").addEventListener("click", () => {
  const link = document.createElement("a");
  link.href = URL.createObjectURL(new Blob([viewer.sceneJson()], { type: "application/json" }));
  link.download = "scene.json";
  link.click();
});
new ResizeObserver(draw).observe(canvas);

const query = settingsFromUrl();
edits = query.filter(([n]) => n === "set").map(([, v]) => [v.slice(0, v.indexOf("=")), v.slice(v.indexOf("=") + 1)]);
const wanted = Object.fromEntries(query.filter(([n]) => n !== "set"));
if (wanted.renderer) document.getElementById("renderer").value = wanted.renderer;
source = { scene: wanted.scene ?? "", renderer: wanted.renderer ?? "", samples: "" };
if (wanted.samples) {
  document.getElementById("samples").value = wanted.samples;
  setSamples(wanted.samples);
}
document.getElementById("status").textContent = "";
if (source.scene) await openUrl(source.scene);
