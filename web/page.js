// What the pages share: starting lightpack.js, a page's settings in its URL, the SVG plot of the
// CPU reference's curves, and drawing the canvas at its displayed size. Every page exposes what
// it shows as window.lightpackPage, for scripts and the browser tests (tests/web/).

/** Starts the WebAssembly module (lightpack.js is loaded by a <script> tag before this). */
export async function startLightpack() {
  const status = document.getElementById("status");
  try {
    return await window.createLightpack();
  } catch (error) {
    if (status) status.textContent = `lightpack.js did not start: ${error}`;
    throw error;
  }
}

/** The page's settings from its URL query, [[NAME, VALUE], ...] in order (repeated "set" too). */
export function settingsFromUrl() {
  return [...new URLSearchParams(location.search).entries()];
}

/** Writes `settings` ([[NAME, VALUE], ...]) into the URL without a reload: share it as a link. */
export function writeUrl(settings) {
  const query = new URLSearchParams(settings).toString();
  history.replaceState(null, "", query ? `?${query}` : location.pathname);
}

/** The canvas's size in device pixels, and the same size set on its drawing buffer. */
export function fitCanvas(canvas) {
  const width = Math.max(1, Math.round(canvas.clientWidth * devicePixelRatio));
  const height = Math.max(1, Math.round(canvas.clientHeight * devicePixelRatio));
  if (canvas.width !== width || canvas.height !== height) {
    canvas.width = width;
    canvas.height = height;
  }
  return [width, height];
}

const SVG = "http://www.w3.org/2000/svg";
const COLORS = { f: "#ffc850", spotF: "#ffc850", unclamped: "#969696", rebased: "#5ac8ff", gltf: "#e66ee6" };

function svgElement(name, attributes, parent) {
  const element = document.createElementNS(SVG, name);
  for (const [key, value] of Object.entries(attributes)) element.setAttribute(key, value);
  parent.appendChild(element);
  return element;
}

/**
 * Draws `curves` ([{name, dashed, values}]) over `xs` into the <svg> `svg`, y over [0, yMax], with
 * vertical `markers` ([{x, label}]), a legend and axis labels. Each curve is a <polyline> with
 * data-curve = its name; the values plotted are kept in window.lightpackPage.plotted.
 */
export function plot(svg, xs, curves, yMax, markers = [], xLabel = "") {
  const width = 440, height = 220, left = 40, bottom = 24, top = 8, right = 8;
  svg.setAttribute("viewBox", `0 0 ${width} ${height}`);
  svg.replaceChildren();
  const x0 = xs[0], x1 = xs[xs.length - 1];
  const px = (x) => left + ((x - x0) / (x1 - x0 || 1)) * (width - left - right);
  const py = (y) => height - bottom - (Math.min(Math.max(y, 0), yMax) / yMax) * (height - bottom - top);
  svgElement("rect", { x: left, y: top, width: width - left - right, height: height - bottom - top, class: "frame" }, svg);
  for (const y of [0, 0.5, 1].filter((v) => v <= yMax)) {
    svgElement("line", { x1: left, x2: width - right, y1: py(y), y2: py(y), class: "grid" }, svg);
    svgElement("text", { x: left - 4, y: py(y) + 4, class: "tick", "text-anchor": "end" }, svg).textContent = y;
  }
  svgElement("text", { x: left, y: height - 6, class: "tick" }, svg).textContent = x0.toPrecision(3);
  svgElement("text", { x: width - right, y: height - 6, class: "tick", "text-anchor": "end" }, svg).textContent =
    `${x1.toPrecision(4)} ${xLabel}`;
  markers.forEach((marker, i) => {
    svgElement("line", { x1: px(marker.x), x2: px(marker.x), y1: top, y2: height - bottom, class: "marker" }, svg);
    svgElement("text", { x: px(marker.x) + 3, y: top + 12 + 12 * i, class: "tick" }, svg).textContent = marker.label;
  });
  curves.forEach((curve, i) => {
    const points = xs.map((x, k) => `${px(x).toFixed(2)},${py(curve.values[k]).toFixed(2)}`).join(" ");
    svgElement("polyline", { points, "data-curve": curve.name, stroke: COLORS[curve.name] || "#fff",
                             "stroke-dasharray": curve.dashed ? "5 4" : "none", class: "curve" }, svg);
    svgElement("text", { x: width - right - 4, y: top + 14 + 14 * i, fill: COLORS[curve.name] || "#fff",
                         "text-anchor": "end", class: "legend" }, svg).textContent = curve.name;
  });
  window.lightpackPage.plotted = { xs, curves };
}

/** The packed vec4s of one light, as the shader receives them (the lecture's four arrays). */
export function showPacked(element, packed) {
  const row = (name, v) => `<tr><th>${name}</th>${v.map((c) => `<td>${c.toFixed(4)}</td>`).join("")}</tr>`;
  element.innerHTML = `<table><tr><th></th><th>x</th><th>y</th><th>z</th><th>w</th></tr>${row("position", packed.position)}` +
    `${row("color", packed.color)}${row("spotDirection", packed.spotDirection)}${row("attenuation", packed.attenuation)}</table>`;
}

/** "#rrggbb" from linear [r, g, b] in [0, 1] (the value itself, as the desktop's colour edit shows it). */
export const hexOf = (rgb) => "#" + rgb.map((c) => Math.round(Math.min(Math.max(c, 0), 1) * 255).toString(16).padStart(2, "0")).join("");
/** "r,g,b" from "#rrggbb" (the settings' form of a colour). */
export const colorSetting = (hex) => [1, 3, 5].map((i) => +(parseInt(hex.slice(i, i + 2), 16) / 255).toFixed(6)).join(",");

/** Redraws after the next frame's layout, once per frame however many changes came in. */
export function frameScheduler(draw) {
  let pending = false;
  return () => {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => {
      pending = false;
      draw();
    });
  };
}
