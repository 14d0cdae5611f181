// The web pages in a real browser: Debian's chromium, headless (WebGL 2 through SwiftShader),
// driven by playwright-core. Checked (docs/web.md#tests):
//  - every page loads and draws with no console error and no uncaught exception;
//  - each explorer's plotted curves equal the desktop explorer's CPU-reference CSV within 1e-6;
//  - each explorer's and the viewer's 3D view equals `lightpack render` of the same scene (the
//    page's own scene JSON) within 2/255 on 99 % of pixels;
//  - moving each slider changes the 3D view where it changes the light, and the plot where it
//    changes a plotted curve; the URL keeps every setting (a reload shows the same state);
//  - the viewer opens examples/four-lights.json by URL, from picked files and from a drop, shows four hues,
//    edits a light, and keeps the edit in its URL; the clustered renderer, shadows and the
//    environment light draw the desktop's pictures; the environment's controls work.
// Usage: node pages.test.mjs SITE_DIR LIGHTPACK WORK_DIR XVFB_RUN CHROMIUM [SCREENSHOT_DIR]
// With SCREENSHOT_DIR, the pages as the checks leave them are saved there (the README's pictures).
import { chromium } from "playwright-core";
import { execFileSync } from "node:child_process";
import { createServer } from "node:http";
import { readFileSync, writeFileSync, existsSync } from "node:fs";
import { extname, join, normalize } from "node:path";

const [site, lightpack, work, withXvfb, xvfb, chromiumPath, screenshots] = process.argv.slice(2);
const screenshot = (page, name) => screenshots && page.screenshot({ path: join(screenshots, `web-${name}.png`) });
const failures = [];
const check = (ok, what) => {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) failures.push(what);
};

// A static server for SITE_DIR on a free port (what "serve build/web anywhere static" means).
const types = { ".html": "text/html", ".js": "text/javascript", ".mjs": "text/javascript", ".css": "text/css",
                ".wasm": "application/wasm", ".json": "application/json", ".png": "image/png" };
const server = createServer((request, response) => {
  const path = normalize(join(site, decodeURIComponent(new URL(request.url, "http://x").pathname)));
  if (!path.startsWith(normalize(site)) || !existsSync(path)) return response.writeHead(404).end();
  response.writeHead(200, { "content-type": types[extname(path)] ?? "application/octet-stream" }).end(readFileSync(path));
});
await new Promise((resolve) => server.listen(0, "127.0.0.1", resolve));
const origin = `http://127.0.0.1:${server.address().port}`;

const browser = await chromium.launch({ executablePath: chromiumPath,
                                        args: ["--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-sandbox"] });
const context = await browser.newContext({ viewport: { width: 1100, height: 640 }, deviceScaleFactor: 1 });

// Opens `path`, collecting console errors and uncaught exceptions, until the page has drawn.
async function open(path, errors, draws = true) {
  const page = await context.newPage();
  page.on("console", (m) => m.type() === "error" && errors.push(`${path}: console: ${m.text()}`));
  page.on("pageerror", (e) => errors.push(`${path}: ${e.message}`));
  await page.goto(`${origin}/${path}`);
  if (draws) await page.waitForFunction(() => window.lightpackPage?.frames > 0, null, { timeout: 120000 });
  return page;
}
const frames = (page) => page.evaluate(() => window.lightpackPage.frames);
async function nextFrame(page, after) {
  await page.waitForFunction((n) => window.lightpackPage.frames > n, after, { timeout: 60000 });
}

// Pixels stay in the page (a 640 × 640 canvas is 1.6 M numbers): window.__snapshots[key] holds
// the canvas's RGBA bytes (top row first), or a PNG's decoded by the same browser.
const snapshot = (page, key) => page.evaluate((k) => {
  const gl = document.getElementById("view");
  const c = Object.assign(document.createElement("canvas"), { width: gl.width, height: gl.height });
  const g = c.getContext("2d");
  g.drawImage(gl, 0, 0);
  (window.__snapshots ??= {})[k] = g.getImageData(0, 0, c.width, c.height);
  return [c.width, c.height];
}, key);
const pngSnapshot = (page, key, file) => page.evaluate(async ([k, src]) => {
  const image = new Image();
  image.src = src;
  await image.decode();
  const c = Object.assign(document.createElement("canvas"), { width: image.width, height: image.height });
  const g = c.getContext("2d");
  g.drawImage(image, 0, 0);
  (window.__snapshots ??= {})[k] = g.getImageData(0, 0, c.width, c.height);
}, [key, `data:image/png;base64,${readFileSync(file).toString("base64")}`]);
// The share of pixels whose every channel is within `tolerance` between two snapshots.
const agreement = (page, a, b, tolerance) => page.evaluate(([a, b, t]) => {
  const [x, y] = [window.__snapshots[a], window.__snapshots[b]];
  if (x.width !== y.width || x.height !== y.height) return 0;
  let same = 0;
  for (let i = 0; i < x.data.length; i += 4) {
    same += Math.max(Math.abs(x.data[i] - y.data[i]), Math.abs(x.data[i + 1] - y.data[i + 1]), Math.abs(x.data[i + 2] - y.data[i + 2])) <= t;
  }
  return same / (x.data.length / 4);
}, [a, b, tolerance]);

// The page's scene rendered by the desktop's `lightpack render` at the canvas's size.
// `scene`: the page's scene JSON, or (a scene with files beside it) the path of its file.
async function desktopAgreement(page, name, scene, renderer = "auto", samples = 4) {
  const [width, height] = await snapshot(page, "shown");
  const png = join(work, `${name}-desktop.png`);
  if (scene.trimStart().startsWith("{")) {
    writeFileSync(join(work, `${name}.json`), scene);
    scene = join(work, `${name}.json`);
  }
  execFileSync(lightpack, ["render", scene, "-o", png, "--size", `${width}x${height}`, "--renderer", renderer, "--samples", `${samples}`],
               { stdio: ["ignore", "ignore", "inherit"] });
  await pngSnapshot(page, "desktop", png);
  const share = await agreement(page, "shown", "desktop", 2);
  check(share >= 0.99, `${name}: the 3D view equals lightpack render within 2/255 on ${(100 * share).toFixed(2)} % of pixels (>= 99 %)`);
}

// The desktop explorer's CSV of its plot (CPU reference), for the same --set values.
function desktopCurves(explorer, settings) {
  const csv = join(work, `${explorer}.csv`);
  const sets = settings.flatMap(([n, v]) => ["--set", `${n}=${v}`]);
  execFileSync(withXvfb, [xvfb, lightpack, "explore", explorer, ...sets, "--plot-csv", csv, "--frames", "1"],
               { stdio: ["ignore", "ignore", "inherit"] });
  const [header, ...rows] = readFileSync(csv, "utf8").trim().split("\n");
  const names = header.split(",");
  return Object.fromEntries(names.map((n, c) => [n, rows.map((r) => Number(r.split(",")[c]))]));
}
function curvesAgree(name, plotted, csv, xName) {
  let worst = 0, compared = 0;
  const columns = [[plotted.xs, csv[xName]], ...plotted.curves.map((c) => [c.values, csv[c.name]])];
  for (const [mine, theirs] of columns) {
    if (!theirs || theirs.length !== mine.length) return check(false, `${name}: the plot has the desktop's curves and samples`);
    mine.forEach((v, i) => { worst = Math.max(worst, Math.abs(v - theirs[i]) / Math.max(1, Math.abs(theirs[i]))); compared++; });
  }
  check(worst <= 1e-6, `${name}: ${compared} plotted values equal the desktop's CPU reference (worst ${worst.toExponential(2)} <= 1e-6)`);
}

const plotOf = (page) => page.evaluate(() => window.lightpackPage.plotted);
// Whether two plots differ anywhere by more than float rounding can move them: spotF is steep in
// its fade band, so the direction's rounding alone moves it by a few 1e-6.
const plotsDiffer = (a, b) => a.xs.length !== b.xs.length || a.curves.length !== b.curves.length ||
  [[a.xs, b.xs], ...a.curves.map((c, i) => [c.values, b.curves[i].values])].some(([u, v]) => u.some((x, k) => Math.abs(x - v[k]) > 1e-4));

// Moves every slider of an explorer; `plotted` names the controls its plot depends on.
async function slidersChange(page, name, plotted) {
  const controls = await page.evaluate(() => [...document.querySelectorAll("#controls input[type=range]")].map((e) => e.name));
  for (const control of controls) {
    await snapshot(page, "before");
    const before = { plot: await plotOf(page), frames: await frames(page) };
    await page.evaluate((n) => {
      const input = document.querySelector(`#controls input[name="${n}"]`);
      input.value = +input.value + (+input.value > 500 ? -60 : 60);  // 6 % of its travel: the scene stays lit
      input.dispatchEvent(new Event("input", { bubbles: true }));
    }, control);
    await nextFrame(page, before.frames);
    await snapshot(page, "after");
    const viewChanged = (await agreement(page, "before", "after", 0)) < 1;
    const plotChanged = plotsDiffer(before.plot, await plotOf(page));
    const wantPlot = plotted.includes(control.split(".")[0]), wantView = control !== "maxDistance";
    check(viewChanged === wantView && plotChanged === wantPlot,
          `${name}: moving ${control} ${wantView ? "changes" : "keeps"} the 3D view and ${wantPlot ? "changes" : "keeps"} the plot` +
          ` (view ${viewChanged ? "changed" : "kept"}, plot ${plotChanged ? "changed" : "kept"})`);
  }
}

// Fills the design fields, presses solve and reads the model's answer.
async function solveDesign(page, values) {
  const frames0 = await frames(page);
  await page.evaluate((v) => {
    const fieldset = document.querySelector("#c-design-0").closest("fieldset");
    fieldset.querySelectorAll("input").forEach((input, i) => { input.value = v[i] ?? ""; });
    fieldset.querySelector("button").click();
  }, values);
  await nextFrame(page, frames0);
  return page.evaluate(() => window.lightpackPage.model);
}

// The design panel: a goal solved (terms checked against values solved by hand), its markers on
// the plot, and a goal no terms can meet answered with the solver's reason.
async function designChecks(page, file, { good, expected, markers, bad, reason }) {
  const model = await solveDesign(page, good);
  const settings = Object.fromEntries(model.settings);
  const worst = Math.max(...Object.entries(expected).map(([name, value]) => Math.abs(+settings[name] - value)));
  check(model.error === "" && worst < 1e-5, `${file}: design ${good.join(",")} solves to ${JSON.stringify(expected)} ` +
        `(worst ${worst.toExponential(2)}${model.error ? "; " + model.error : ""})`);
  check(model.designMarkers.length === markers, `${file}: the design's ${markers} distances are marked on the plot ` +
        `(${model.designMarkers.length})`);
  const refused = await solveDesign(page, bad);
  check(refused.error.includes(reason), `${file}: design ${bad.join(",")} is refused with its reason (${refused.error})`);
}

async function explorerChecks(file, explorer, settings, plotted, errors, design) {
  const query = new URLSearchParams(settings).toString();
  const page = await open(`${file}?${query}`, errors);
  const model = await page.evaluate(() => window.lightpackPage.model);
  check(model.error === "", `${file}: the URL's settings are all valid (${model.error || "no message"})`);
  curvesAgree(file, await page.evaluate(() => window.lightpackPage.plotted), desktopCurves(explorer, settings),
              explorer === "attenuation" ? "distance" : "angle");
  await desktopAgreement(page, explorer, await page.evaluate(() => window.lightpackPageScene()));
  await screenshot(page, explorer);
  const firstRender = await page.evaluate(() => window.lightpackPage.firstRenderMs);
  await slidersChange(page, file, plotted);
  const url = page.url(), state = JSON.stringify(await page.evaluate(() => window.lightpackPage.model.settings));
  await page.goto(url);
  await page.waitForFunction(() => window.lightpackPage?.frames > 0, null, { timeout: 120000 });
  check(state === (await page.evaluate(() => JSON.stringify(window.lightpackPage.model.settings))),
        `${file}: reloading its URL restores every setting`);
  await designChecks(page, file, design);
  await page.close();
  return firstRender;
}

// Pixels by hue: how many are clearly red, yellow, green and blue (the four lights' colours).
async function hues(page) {
  await snapshot(page, "hues");
  return page.evaluate(() => {
    const { data } = window.__snapshots.hues;
    const counts = { red: 0, yellow: 0, green: 0, blue: 0 };
    for (let i = 0; i < data.length; i += 4) {
      const [r, g, b] = [data[i] / 255, data[i + 1] / 255, data[i + 2] / 255];
      const max = Math.max(r, g, b), min = Math.min(r, g, b);
      if (max < 0.25 || (max - min) / max < 0.45) continue;
      const h = max === r ? (g - b) / (max - min) : max === g ? 2 + (b - r) / (max - min) : 4 + (r - g) / (max - min);
      const hue = (h * 60 + 360) % 360;
      if (hue < 20 || hue >= 340) counts.red++;
      else if (hue >= 35 && hue < 70) counts.yellow++;
      else if (hue >= 90 && hue < 160) counts.green++;
      else if (hue >= 190 && hue < 260) counts.blue++;
    }
    return { counts, total: data.length / 4 };
  });
}
const fourHues = ({ counts, total }) => Object.values(counts).every((n) => n >= 0.003 * total);

// The mean of a snapshot's RGB bytes (0-255).
const meanByte = (page, key) => page.evaluate((k) => {
  const { data } = window.__snapshots[k];
  let sum = 0;
  for (let i = 0; i < data.length; i += 4) sum += data[i] + data[i + 1] + data[i + 2];
  return sum / (3 * data.length / 4);
}, key);
async function changeControl(page, id, value) {
  const before = await frames(page);
  await page.evaluate(([i, v]) => {
    const input = document.getElementById(i);
    input.value = v;
    input.dispatchEvent(new Event(input.tagName === "SELECT" ? "change" : "input", { bubbles: true }));
  }, [id, value]);
  await nextFrame(page, before);
}

// The environment light in WebGL 2 (prefiltered on the GPU at load, as on the desktop): the
// desktop's picture; its controls change the view and stay in the URL; a glTF file with no
// lights gets the neutral studio, as `lightpack view` gives it.
async function environmentChecks(page) {
  const scene = join(site, "examples", "environment.json");
  await page.goto(`${origin}/viewer.html?scene=examples/environment.json`);
  await page.waitForFunction(() => window.lightpackPage?.frames > 0, null, { timeout: 120000 });
  const prefilterMs = await page.evaluate(() => window.lightpackPage.environmentPrefilterMs);
  check(prefilterMs > 0, `viewer: the neutral studio was prefiltered on the GPU (in ${Math.round(prefilterMs)} ms)`);
  await desktopAgreement(page, "viewer-environment", scene);
  await screenshot(page, "viewer-environment");
  const lit = await meanByte(page, "shown");
  await changeControl(page, "env-intensity", "0.25");
  await snapshot(page, "dimmer");
  const dimmer = await meanByte(page, "dimmer");
  check(dimmer < 0.8 * lit, `viewer: the environment's intensity slider at 0.25 dims the view (mean ${lit.toFixed(1)} -> ${dimmer.toFixed(1)})`);
  await page.waitForFunction(() => location.search.includes("environment.intensity"));
  await page.goto(page.url());
  await page.waitForFunction(() => window.lightpackPage?.frames > 0, null, { timeout: 120000 });
  check((await page.evaluate(() => window.lightpackPage.scene.environment?.intensity)) === 0.25,
        "viewer: the environment's intensity survives a reload of the URL");
  // A panorama of the user's: a 16 × 8 Radiance file of one warm colour (RGBE 128, 64, 32, 129:
  // radiance 1, 0.5, 0.25), picked in the environment panel, lights the spheres warm.
  const hdr = join(work, "warm.hdr");
  writeFileSync(hdr, Buffer.concat([Buffer.from("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8 +X 16\n"),
                                    Buffer.from(Array(16 * 8).fill([128, 64, 32, 129]).flat())]));
  const warmth = async (key) => {
    await snapshot(page, key);
    return page.evaluate((k) => {
      const { data } = window.__snapshots[k];
      let r = 0, b = 0;
      for (let i = 0; i < data.length; i += 4) r += data[i], b += data[i + 2];
      return r / Math.max(b, 1);
    }, key);
  };
  const studio = await warmth("studio");
  await changeControl(page, "env-intensity", "0.5");  // a slider's edit, then another panorama: it is kept
  const framesBefore = await frames(page);
  await page.setInputFiles("#env-open", [hdr]);
  await page.waitForFunction(() => window.lightpackPage.scene?.environment?.file === "warm.hdr", null, { timeout: 120000 });
  await nextFrame(page, framesBefore);
  const warm = await warmth("warm");
  const kept = await page.evaluate(() => window.lightpackPage.scene.environment.intensity);
  check(warm > 1.3 * studio && kept === 0.5,
        `viewer: a panorama picked in the environment panel lights the scene (red / blue ${studio.toFixed(2)} -> ${warm.toFixed(2)}) at the slider's intensity (${kept})`);
  await changeControl(page, "env-file", "neutral");
  check((await page.evaluate(() => [...document.getElementById("env-file").options].map((o) => o.value))).includes("warm.hdr"),
        "viewer: the panorama opened stays offered after switching back to the studio");
  await changeControl(page, "env-file", "none");
  await snapshot(page, "unlit");
  const unlit = await meanByte(page, "unlit");
  check(unlit < 1, `viewer: environment "none" leaves examples/environment.json (no lights, no ambient) black (mean ${unlit.toFixed(2)})`);
  const json = JSON.parse(readFileSync(scene, "utf8"));
  delete json.environment;
  writeFileSync(join(work, "unlit.json"), JSON.stringify(json));
  execFileSync(lightpack, ["convert", join(work, "unlit.json"), join(work, "unlit.glb")], { stdio: ["ignore", "ignore", "inherit"] });
  await page.goto(`${origin}/viewer.html`);
  await page.setInputFiles("#files", [join(work, "unlit.glb")]);
  await page.waitForFunction(() => window.lightpackPage?.frames > 0, null, { timeout: 120000 });
  const environment = await page.evaluate(() => window.lightpackPage.scene.environment?.file);
  const said = await page.evaluate(() => document.getElementById("message").textContent);
  check(environment === "neutral" && said.includes("neutral studio"),
        `viewer: a glTF file with no lights is lit by the neutral studio and says so (${environment}; "${said}")`);
}

// Anti-aliasing in WebGL 2 (4 samples as 4 passes, each tone-mapped before the average): a quad
// glowing 50× above white on black, turned 17°, has edge pixels between black and white (none
// with 1 sample; almost none if the passes were averaged before the clamp), and equals the
// desktop's 4× MSAA render.
async function antiAliasingChecks(page) {
  const quad = { camera: { type: "orthographic", position: [0, 10, 0], target: [0, 0, 0], up: [0, 0, -1], height: 10, near: 1, far: 20 },
                 ambient: [0, 0, 0], lights: [], materials: { glow: { model: "pbr", baseColor: [0, 0, 0], emissive: [50, 50, 50] } },
                 objects: [{ mesh: "plane", material: "glow", rotation: [0, 17, 0], scale: [8, 1, 6] }] };
  const file = join(work, "bright-quad.json");
  writeFileSync(file, JSON.stringify(quad));
  const between = async (key) => {
    await snapshot(page, key);
    return page.evaluate((k) => {
      const { data } = window.__snapshots[k];
      let n = 0;
      for (let i = 0; i < data.length; i += 4) n += data[i] > 20 && data[i] < 235;
      return n;
    }, key);
  };
  await page.goto(`${origin}/viewer.html`);
  await page.setInputFiles("#files", [file]);
  await page.waitForFunction(() => window.lightpackPage?.frames > 0, null, { timeout: 120000 });
  const four = await between("aa-four");
  await desktopAgreement(page, "viewer-anti-aliasing", file);
  await changeControl(page, "samples", "1");
  const one = await between("aa-one");
  check(four > 300 && one === 0, `viewer: 4 samples give the bright quad's edges ${four} pixels between black and white (> 300), 1 sample ${one}`);
  await page.waitForFunction(() => location.search.includes("samples=1"));
}

async function viewerChecks(errors) {
  // One sample on both sides where the shading itself is compared: the web's 4 samples are shaded
  // each (passes), the desktop's MSAA once per pixel, so textured surfaces differ by a little blur.
  const page = await open("viewer.html?scene=examples/four-lights.json&samples=1", errors);
  const firstRender = await page.evaluate(() => window.lightpackPage.firstRenderMs);
  let seen = await hues(page);
  check(fourHues(seen), `viewer: examples/four-lights.json shows four hues (${JSON.stringify(seen.counts)})`);
  await screenshot(page, "viewer");
  const fourLights = join(site, "examples", "four-lights.json");
  await desktopAgreement(page, "viewer-four-lights", fourLights, "auto", 1);
  // Light 0 (red) off through its intensity slider; the edit is in the URL and survives a reload.
  await page.evaluate(() => {
    const input = document.getElementById("l0-intensity");
    input.value = 0;
    input.dispatchEvent(new Event("input", { bubbles: true }));
  });
  await page.waitForFunction(() => location.search.includes("intensity"));
  await page.goto(page.url());
  await page.waitForFunction(() => window.lightpackPage?.frames > 0, null, { timeout: 120000 });
  seen = await hues(page);
  check(seen.counts.red < 0.001 * seen.total && seen.counts.green > 0.003 * seen.total,
        `viewer: light 0's intensity 0, from its slider, survives a reload of the URL (red ${seen.counts.red}, green ${seen.counts.green})`);
  // The clustered renderer in WebGL 2 (texel tables in 2D textures) draws the desktop's picture.
  await page.goto(`${origin}/viewer.html?scene=examples/four-lights.json&renderer=clustered&samples=1`);
  await page.waitForFunction(() => window.lightpackPage?.frames > 0 && window.lightpackPage.renderer === "clustered", null, { timeout: 120000 });
  await desktopAgreement(page, "viewer-clustered", fourLights, "clustered", 1);
  // Shadows in WebGL 2: depth-texture arrays and sampler2DArrayShadow, as on the desktop.
  await page.goto(`${origin}/viewer.html?scene=examples/shadows.json`);
  await page.waitForFunction(() => window.lightpackPage?.frames > 0, null, { timeout: 120000 });
  await desktopAgreement(page, "viewer-shadows", join(site, "examples", "shadows.json"));
  await environmentChecks(page);
  await antiAliasingChecks(page);
  // The same scene from picked files (flat: the page finds textures/ and models/ by name).
  await page.goto(`${origin}/viewer.html`);
  await page.setInputFiles("#files", ["four-lights.json", "textures/checker.png", "textures/bricks.png", "models/torus.obj"]
    .map((f) => join(site, "examples", f)));
  await page.waitForFunction(() => window.lightpackPage?.frames > 0, null, { timeout: 120000 });
  check(fourHues(await hues(page)), "viewer: the scene and its assets picked as files show four hues");
  // ... and dropped on the page (a drop event carrying the same four files).
  await page.goto(`${origin}/viewer.html`);
  await page.evaluate(async (names) => {
    const transfer = new DataTransfer();
    for (const name of names) {
      const bytes = await (await fetch(`examples/${name}`)).arrayBuffer();
      transfer.items.add(new File([bytes], name.split("/").pop()));
    }
    document.dispatchEvent(new DragEvent("drop", { dataTransfer: transfer, bubbles: true, cancelable: true }));
  }, ["four-lights.json", "textures/checker.png", "textures/bricks.png", "models/torus.obj"]);
  await page.waitForFunction(() => window.lightpackPage?.frames > 0, null, { timeout: 120000 });
  check(fourHues(await hues(page)), "viewer: the scene and its assets dropped on the page show four hues");
  await page.close();
  return firstRender;
}

const errors = [];
const times = {};
try {
  const index = await open("index.html", errors, false);  // links only: nothing to draw
  check((await index.locator("a[href]").count()) >= 3, "index.html links the three pages");
  await index.close();
  times.attenuation = await explorerChecks("attenuation.html", "attenuation",
    [["A0", "1"], ["A1", "0.35"], ["A2", "0.44"], ["color", "1,0.9,0.75"], ["intensity", "3"], ["height", "1.5"],
     ["range", "12"], ["maxDistance", "20"]], ["A0", "A1", "A2", "range", "maxDistance"], errors,
    // Full until 1, half at 2, A1 = 0: A0 + A2 = 1, A0 + 4 A2 = 2 (by hand: A0 = 2/3, A2 = 1/3, no range).
    { good: ["1", "2"], expected: { A0: 2 / 3, A1: 0, A2: 1 / 3, range: 0 }, markers: 2,
      bad: ["2", "2.5"], reason: "half at 2.5 comes too soon after full until 2" });
  times.spotlight = await explorerChecks("spotlight.html", "spotlight",
    [["outerAngle", "35"], ["innerAngle", "25"], ["hardEdge", "0"], ["position", "0.5,4,0"], ["direction", "0.1,-1,0"],
     ["color", "1,0.95,0.85"], ["intensity", "2"]], ["outerAngle", "innerAngle"], errors,
    // cos inner = 2 cos 25° − cos 30° = 0.9465902: 18.8105°.
    { good: ["25", "30"], expected: { outerAngle: 30, innerAngle: 18.8105, hardEdge: 0 }, markers: 1,
      bad: ["20", "30"], reason: "half at 20° is too close to the axis for dark beyond 30°" });
  times.viewer = await viewerChecks(errors);
} catch (error) {
  check(false, `the browser tests ran to the end (${error.stack ?? error})`);
}
check(errors.length === 0, `no console errors and no uncaught exceptions${errors.length ? ": " + errors.join("; ") : ""}`);
console.log(`first render after navigation (ms, headless chromium, SwiftShader): ${JSON.stringify(times)}`);
await browser.close();
server.close();
if (failures.length) {
  console.log(`${failures.length} browser check(s) failed`);
  process.exit(1);
}
