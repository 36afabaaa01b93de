// Drawing the scene from above on a canvas: world metres <-> canvas pixels, walls, agents.
"use strict";

const ROBOT_COLOR = "#1f5fbf";
// Human k's colour (an episode has at most 4 humans): orange, magenta, violet, gold.
const HUMAN_COLORS = ["#d0621b", "#c21a80", "#7a3fc9", "#c9a400"];

// The legend under `element`: the robot, each of `humans` humans ("human" alone, else
// "human 0", "human 1", ... as in the log) and the goals' crosses.
function showLegend(element, humans) {
  element.innerHTML = "";
  const names = humans === 1 ? ["human"] : Array.from({ length: humans }, (_, k) => `human ${k}`);
  const entries = [["robot", ROBOT_COLOR], ...names.map((name, k) => [name, HUMAN_COLORS[k]])];
  for (const [name, color] of entries) {
    const swatch = document.createElement("span");
    swatch.style.background = color;
    element.append(swatch, document.createTextNode(name + " "));
  }
  element.append(document.createTextNode("\u00d7 goals"));
}

function rgb(c) {
  return `rgb(${Math.round(c[0] * 255)}, ${Math.round(c[1] * 255)}, ${Math.round(c[2] * 255)})`;
}

// A view of `scene` on `canvas`: pixels per metre fitted to the canvas, y up.
function makeView(canvas, scene) {
  const [xmin, xmax, ymin, ymax] = scene.bounds;
  const scale = Math.min(canvas.width / (xmax - xmin), canvas.height / (ymax - ymin));
  return {
    scene, canvas, scale,
    toPixel: (x, y) => [(x - xmin) * scale, (ymax - y) * scale],
    toWorld: (px, py) => [px / scale + xmin, ymax - py / scale],
  };
}

function drawScene(ctx, view) {
  drawFloor(ctx, view);
  drawObstacles(ctx, view);
}

function drawFloor(ctx, view) {
  ctx.fillStyle = rgb(view.scene.floor_color);
  ctx.fillRect(0, 0, view.canvas.width, view.canvas.height);
}

function drawObstacles(ctx, view) {
  for (const o of view.scene.obstacles) {
    ctx.beginPath();
    o.polygon.forEach(([x, y], i) => {
      const [px, py] = view.toPixel(x, y);
      if (i === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
    });
    ctx.closePath();
    ctx.fillStyle = rgb(o.color);
    ctx.fill();
  }
}

function drawPath(ctx, view, points, color, width = 2, dash = []) {
  if (!points || points.length < 2) return;
  ctx.beginPath();
  points.forEach(([x, y], i) => {
    const [px, py] = view.toPixel(x, y);
    if (i === 0) ctx.moveTo(px, py); else ctx.lineTo(px, py);
  });
  ctx.strokeStyle = color;
  ctx.lineWidth = width;
  ctx.setLineDash(dash);
  ctx.stroke();
  ctx.setLineDash([]);
}

function drawDisk(ctx, view, p, radius, color, fill = true) {
  const [px, py] = view.toPixel(p[0], p[1]);
  ctx.beginPath();
  ctx.arc(px, py, radius * view.scale, 0, 2 * Math.PI);
  if (fill) { ctx.fillStyle = color; ctx.fill(); }
  ctx.strokeStyle = fill ? "#000" : color;
  ctx.lineWidth = fill ? 1 : 2;
  ctx.stroke();
}

function drawGoal(ctx, view, p, color) {
  const [px, py] = view.toPixel(p[0], p[1]);
  const r = 0.15 * view.scale;
  ctx.strokeStyle = color;
  ctx.lineWidth = 3;
  ctx.beginPath();
  ctx.moveTo(px - r, py - r); ctx.lineTo(px + r, py + r);
  ctx.moveTo(px - r, py + r); ctx.lineTo(px + r, py - r);
  ctx.stroke();
}

// A colour map for reward values in [0, 1], viridis-like: purple, teal, yellow.
const HEAT = [[68, 1, 84], [33, 145, 140], [253, 231, 37]];
function heat(v) {
  const t = Math.max(0, Math.min(1, v)) * (HEAT.length - 1);
  const i = Math.min(HEAT.length - 2, Math.floor(t));
  return HEAT[i].map((a, k) => Math.round(a + (HEAT[i + 1][k] - a) * (t - i)));
}

async function fetchJSON(url) {
  const r = await fetch(url);
  if (!r.ok) throw new Error(`${url}: HTTP ${r.status}`);
  return r.json();
}
